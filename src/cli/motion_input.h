// Options shared by every command that reads a motion, and the reading itself.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "dyncomic/motion/load.h"

namespace dyncomic::cli {

struct MotionInput {
  std::string path;                        // the motion file; "-" for standard input
  std::string up;                          // --up: "" = detect, else y, z, -y, ...
  std::string frames;                      // --frames A:B: "" = all
  std::string format;                      // --input-format: "" = from the extension
  double fps = 0;                          // --fps: 0 = the file's own rate
  std::string animation, skeleton, array;  // --animation, --skeleton, --array
  int jobs = 0;  // -j: tree-building threads (add_jobs_option); 0 = one per core
};

// Adds the positional MOTION argument and the options of every format
// (--input-format, --fps, --animation, --skeleton, --array); with_up and
// with_frames add --up and --frames.
void add_motion_input(CLI::App& command, MotionInput& input, bool with_up = true,
                      bool with_frames = true);

// Adds -j/--jobs N to a command that builds a snapshot tree: the threads
// that build it (0, the default, for one per core; the tree is the same for
// every count).
void add_jobs_option(CLI::App& command, int& jobs);

// The library's options for `input` in `space`. Throws UsageError for an
// --up, --frames or --input-format that does not parse.
LoadOptions load_options(const MotionInput& input, PoseSpace space = PoseSpace::kNormalized);

// load_motion (motion/load.h) with the warnings on stderr.
Poses load_poses(const MotionInput& input, PoseSpace space = PoseSpace::kNormalized);

}  // namespace dyncomic::cli
