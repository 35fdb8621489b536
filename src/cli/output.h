// Writing a command's output safely.
#pragma once

#include <string>
#include <string_view>

namespace dyncomic::cli {

// Writes `bytes` to `path`, or to standard output when `path` is "-".
// A file is written to a temporary name beside it and renamed into place
// only when complete, so a failed run never leaves a half-written file and
// never clobbers an existing one. Throws InputError naming `path` on failure.
void write_output(const std::string& path, std::string_view bytes);

}  // namespace dyncomic::cli
