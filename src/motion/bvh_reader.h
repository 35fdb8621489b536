// Reading BVH (Biovision Hierarchy) motion files as they are found in the wild.
#pragma once

#include <string>
#include <string_view>

#include "dyncomic/motion/motion.h"

namespace dyncomic {

// Parses a whole BVH text. `file_name` is used in messages and kept as
// Motion::source. Throws InputError ("file:line[:col]: what is wrong") for
// malformed input; warnings (e.g. fewer frame lines than declared: the
// complete frames are kept) go to `warnings`, one line each, when non-null.
Motion read_bvh(std::string_view text, const std::string& file_name,
                std::vector<std::string>* warnings = nullptr);

// Reads and parses a BVH file ("-" reads standard input).
Motion read_bvh_file(const std::string& path, std::vector<std::string>* warnings = nullptr);

}  // namespace dyncomic
