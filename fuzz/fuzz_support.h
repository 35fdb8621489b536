// What every fuzz target shares: the rule that only the library's two
// errors may leave it (docs/conventions.md), and a scratch file for the
// readers that take a path.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <set>
#include <string>
#include <string_view>
#include <unistd.h>

#include "dyncomic/common/error.h"

namespace dyncomic::fuzz {

// Runs `body`; InputError and RequestError are the library's answers to bad
// input and end the run quietly, anything else escaping is a bug (libFuzzer
// records the input that made it).
template <typename Body>
void expect_only_library_errors(Body&& body) {
  try {
    body();
  } catch (const InputError&) {
  } catch (const RequestError&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz: unexpected exception: %s\n", e.what());
    std::abort();
  }
}

inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// A file under the fuzzing process's own name in /dev/shm (memory, not disk)
// holding the current input, for the readers that open files themselves.
// One per extension, removed when the process exits.
inline std::string scratch_file(std::string_view bytes, const std::string& extension) {
  static std::set<std::string> made;
  static const int registered = std::atexit([] {
    for (const std::string& file : made) ::unlink(file.c_str());
  });
  (void)registered;
  const std::string path =
      "/dev/shm/dyncomic-fuzz-" + std::to_string(::getpid()) + "-input" + extension;
  made.insert(path);
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return path;
}

}  // namespace dyncomic::fuzz
