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

// A BVH file read to describe it (`dyncomic info`): every line is checked as
// read_bvh_file checks it, with the same errors and warnings, but the values
// of only `count` evenly spaced frames (sample_frames) are kept; parsing a
// long capture's numbers without storing them all is most of the saving.
struct BvhSample {
  Motion motion;            // the sampled frames only (motion.frame_count of them)
  std::vector<int> frames;  // their indices in the file, ascending
  int frame_count = 0;      // the file's frames
};
BvhSample read_bvh_sample(std::string_view text, const std::string& file_name, int count,
                          std::vector<std::string>* warnings = nullptr,
                          const BvhReadOptions& options = {});
BvhSample read_bvh_sample_file(const std::string& path, int count,
                               std::vector<std::string>* warnings = nullptr,
                               const BvhReadOptions& options = {});

}  // namespace dyncomic
