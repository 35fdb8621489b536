#include "dyncomic/cli/motion_input.h"

#include <charconv>
#include <iostream>

#include "dyncomic/cli/commands.h"
#include "dyncomic/motion/bvh_reader.h"
#include "dyncomic/motion/forward_kinematics.h"
#include "dyncomic/motion/normalize.h"

namespace dyncomic::cli {

void add_motion_input(CLI::App& command, MotionInput& input, bool with_up, bool with_frames) {
  command.add_option("MOTION", input.path, "BVH motion file ('-' reads standard input)")
      ->required();
  if (with_up) {
    command.add_option("--up", input.up,
                       "The file's up axis: y, z, x, -y, -z or -x (default: detected from the "
                       "animated body, head above feet)");
  }
  if (with_frames) {
    command.add_option("--frames", input.frames,
                       "Only frames A:B of the file (0-based, inclusive; ':B' and 'A:' allowed)");
  }
}

FrameRange parse_frame_selection(const std::string& text, int frame_count) {
  const auto colon = text.find(':');
  if (colon == std::string::npos || text.find(':', colon + 1) != std::string::npos)
    throw UsageError("--frames expects A:B (e.g. 0:299), got '" + text + "'");
  auto parse_side = [&](std::string_view side, int fallback) {
    if (side.empty()) return fallback;
    int value = 0;
    const auto result = std::from_chars(side.data(), side.data() + side.size(), value);
    if (result.ec != std::errc() || result.ptr != side.data() + side.size() || value < 0)
      throw UsageError("--frames expects non-negative frame numbers A:B, got '" + text + "'");
    return value;
  };
  const std::string_view all(text);
  const FrameRange range{parse_side(all.substr(0, colon), 0),
                         parse_side(all.substr(colon + 1), frame_count - 1)};
  if (range.first > range.last)
    throw UsageError("--frames " + text + ": the first frame is after the last");
  if (range.last >= frame_count)
    throw UsageError("--frames " + text +
                     ": the motion has frames 0:" + std::to_string(frame_count - 1));
  return range;
}

namespace {

Poses select_frames(const Poses& poses, FrameRange range) {
  Poses selected = poses;
  const auto joints = static_cast<std::size_t>(poses.joint_count());
  selected.positions.assign(
      poses.positions.begin() + static_cast<std::ptrdiff_t>(range.first * joints),
      poses.positions.begin() + static_cast<std::ptrdiff_t>((range.last + 1) * joints));
  selected.frame_count = range.size();
  selected.first_source_frame = poses.first_source_frame + range.first;
  return selected;
}

}  // namespace

Poses load_poses(const MotionInput& input, bool file_space) {
  std::optional<UpAxis> up;
  if (!input.up.empty()) {
    up = parse_up_axis(input.up);
    if (!up) throw UsageError("--up expects y, z, x, -y, -z or -x, got '" + input.up + "'");
  }
  std::vector<std::string> warnings;
  const Motion motion = read_bvh_file(input.path, &warnings);
  for (const auto& warning : warnings) std::cerr << warning << "\n";
  std::optional<FrameRange> range;
  if (!input.frames.empty()) range = parse_frame_selection(input.frames, motion.frame_count);

  Poses poses = compute_world_positions(motion);
  // The up axis and body height are judged on the whole motion, so a
  // selection is seen the same way as the motion it is cut from.
  if (!file_space) poses = normalize_poses(std::move(poses), up);
  if (range) poses = select_frames(poses, *range);
  return poses;
}

}  // namespace dyncomic::cli
