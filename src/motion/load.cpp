#include "dyncomic/motion/load.h"

#include <string>
#include <utility>

#include "dyncomic/common/error.h"
#include "dyncomic/motion/bvh_reader.h"
#include "dyncomic/motion/forward_kinematics.h"
#include "dyncomic/motion/frame_sampling.h"
#include "dyncomic/motion/normalize.h"

namespace dyncomic {
namespace {

// The selected frames of a motion of `frame_count` frames; throws RequestError.
FrameRange frame_selection(const LoadOptions& options, int frame_count) {
  const FrameRange range{options.first_frame.value_or(0),
                         options.last_frame.value_or(frame_count - 1)};
  const std::string text = (options.first_frame ? std::to_string(*options.first_frame) : "") + ":" +
                           (options.last_frame ? std::to_string(*options.last_frame) : "");
  if (range.first < 0 || range.last < 0)
    throw RequestError("frames", text, "frame numbers count from 0");
  if (range.first > range.last)
    throw RequestError("frames", text, "the first frame is after the last");
  if (range.last >= frame_count) {
    throw RequestError("frames", text,
                       "the motion has frames 0:" + std::to_string(frame_count - 1));
  }
  return range;
}

Poses select_frames(Poses poses, FrameRange range) {
  const auto joints = static_cast<std::ptrdiff_t>(poses.joint_count());
  const auto begin = poses.positions.begin();
  poses.positions.erase(begin + (range.last + 1) * joints, poses.positions.end());
  poses.positions.erase(poses.positions.begin(), poses.positions.begin() + range.first * joints);
  poses.positions.shrink_to_fit();
  poses.frame_count = range.size();
  poses.first_source_frame += range.first;
  return poses;
}

}  // namespace

LoadedMotion load_motion(const std::string& path, const LoadOptions& options) {
  LoadedMotion loaded;
  const Motion motion = read_bvh_file(path, &loaded.warnings);
  const bool selects = options.first_frame || options.last_frame;
  std::optional<FrameRange> range;
  if (selects) range = frame_selection(options, motion.frame_count);

  Poses poses = compute_world_positions(motion);
  // The up axis and body height are judged on the whole motion, so a
  // selection is seen the same way as the motion it is cut from.
  if (options.space == PoseSpace::kNormalized)
    poses = normalize_poses(std::move(poses), options.up);
  if (range) poses = select_frames(std::move(poses), *range);
  loaded.poses = std::move(poses);
  return loaded;
}

MotionSummary describe_motion(const std::string& path, const LoadOptions& options) {
  MotionSummary summary;
  const Motion motion = read_bvh_file(path, &summary.warnings);
  // Up axis, height and helper links are judged on evenly spaced frames
  // (frame_sampling.h), so only those need posing.
  const std::vector<int> frames = sample_frames(motion.frame_count, kAnalysisFrames);
  const Poses poses = normalize_poses(compute_world_positions(motion, frames), options.up);

  summary.file = motion.source;
  summary.format = "BVH";
  for (int j = 0; j < poses.joint_count(); ++j) {
    (poses.is_end_site[j] ? summary.end_sites : summary.joints) += 1;
    if (poses.parents[j] < 0) {
      ++summary.subjects;
    } else if (poses.is_helper_link[j]) {
      // Zero-length links (coincident joints) are harmless; a link whose
      // length changes is a helper the method leaves out: worth saying.
      summary.helper_links.push_back(poses.joint_names[poses.parents[j]] + "->" +
                                     poses.joint_names[j]);
    }
  }
  summary.channels = motion.skeleton.channel_count;
  summary.frame_count = motion.frame_count;
  summary.frame_time = motion.frame_time;
  summary.up = poses.file_up;
  summary.up_from_option = options.up.has_value();
  summary.body_height = poses.body_height;
  summary.unit_guess = poses.unit_guess;
  return summary;
}

}  // namespace dyncomic
