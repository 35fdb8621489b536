// Reading BVH (Biovision Hierarchy) motion files as they are found in the wild.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dyncomic/motion/motion.h"

namespace dyncomic {

struct BvhReadOptions {
  // Frames per second given with the request: replaces the file's Frame
  // Time, and makes a file whose Frame Time is unusable (0, negative, not a
  // number, over 60 s) readable, with a warning.
  std::optional<double> fps;
};

// Parses a whole BVH text. `file_name` is used in messages and kept as
// Motion::source. Throws InputError ("file:line[:col]: what is wrong") for
// malformed input; warnings ("file:line: warning: ...", e.g. fewer frame
// lines than declared: the complete frames are kept) go to `warnings`, one
// line each, when non-null. `Frames: 0` gives a skeleton only
// (Motion::frame_count 0).
Motion read_bvh(std::string_view text, const std::string& file_name,
                std::vector<std::string>* warnings = nullptr, const BvhReadOptions& options = {});

// Reads and parses a BVH file ("-" reads standard input).
Motion read_bvh_file(const std::string& path, std::vector<std::string>* warnings = nullptr,
                     const BvhReadOptions& options = {});

}  // namespace dyncomic
