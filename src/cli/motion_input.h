// Options shared by every command that reads a motion, and the reading itself.
#pragma once

#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "dyncomic/motion/motion.h"
#include "dyncomic/motion/poses.h"
#include "dyncomic/snapshot/frame_range.h"

namespace dyncomic::cli {

struct MotionInput {
  std::string path;    // the motion file; "-" for standard input
  std::string up;      // --up: "" = detect, else y, z, -y, ...
  std::string frames;  // --frames A:B: "" = all
};

// Adds the positional MOTION argument; with_up/with_frames add --up and --frames.
void add_motion_input(CLI::App& command, MotionInput& input, bool with_up = true,
                      bool with_frames = true);

// Reads the motion (warnings to stderr), computes world positions and, unless
// `file_space`, normalises them (y-up, body height); then keeps only the
// --frames selection (renumbered from 0; Poses::first_source_frame says where
// it starts in the file). Throws InputError / UsageError.
Poses load_poses(const MotionInput& input, bool file_space = false);

// Parses "A:B" (inclusive, 0-based; either side may be empty: ":B", "A:")
// against a motion of `frame_count` frames. Throws UsageError.
FrameRange parse_frame_selection(const std::string& text, int frame_count);

}  // namespace dyncomic::cli
