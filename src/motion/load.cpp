#include "dyncomic/motion/load.h"

#include <cmath>
#include <string>
#include <utility>

#include "dyncomic/common/error.h"
#include "dyncomic/motion/assimp_reader.h"
#include "dyncomic/motion/bvh_reader.h"
#include "dyncomic/motion/forward_kinematics.h"
#include "dyncomic/motion/frame_sampling.h"
#include "dyncomic/motion/joint_positions.h"
#include "dyncomic/motion/limits.h"
#include "dyncomic/motion/normalize.h"
#include "dyncomic/motion/npy_reader.h"
#include "dyncomic/motion/poses_json_reader.h"
#include "dyncomic/motion/skeleton_presets.h"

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

// The BVH skeleton at rest: every OFFSET, no rotation (position channels
// take their joint's OFFSET, which they replace when animated).
Poses rest_pose(const Motion& motion) {
  Motion rest;
  rest.source = motion.source;
  rest.skeleton = motion.skeleton;
  rest.frame_time = motion.frame_time;
  rest.frame_count = 1;
  rest.channel_values.assign(static_cast<std::size_t>(motion.skeleton.channel_count), 0.0);
  for (const Joint& joint : motion.skeleton.joints) {
    for (std::size_t c = 0; c < joint.channels.size(); ++c) {
      const auto value = static_cast<std::size_t>(joint.first_channel) + c;
      switch (joint.channels[c]) {
        case Channel::kXposition:
          rest.channel_values[value] = joint.offset.x();
          break;
        case Channel::kYposition:
          rest.channel_values[value] = joint.offset.y();
          break;
        case Channel::kZposition:
          rest.channel_values[value] = joint.offset.z();
          break;
        default:
          break;
      }
    }
  }
  return compute_world_positions(rest);
}

// What a reader gives: a BVH's channels (posed by forward kinematics), or
// positions in the file's space. A file with a skeleton but no frames gives
// its rest pose as one frame and says so.
struct SourceMotion {
  std::optional<Motion> motion;  // BVH with frames
  // A description's BVH: `motion` holds only the frames sample_frames(
  // sampled_from, kAnalysisFrames) picks of this many.
  std::optional<int> sampled_from;
  Poses poses;  // every other case
  bool skeleton_only = false;
  SourceLocation no_frames_at;
  std::optional<UpAxis> file_up;  // the up axis the file states
  MotionSummary about;            // format, reader, animations, skeleton, array
};

MotionFormat format_of(const std::string& path, const LoadOptions& options) {
  return options.format == MotionFormat::kAuto ? format_from_path(path) : options.format;
}

// Options meant for another format are a mistake worth naming.
void check_options_apply(MotionFormat format, const LoadOptions& options) {
  const std::string title(format_title(format));
  if (!options.animation.empty() && !is_scene_format(format)) {
    throw RequestError("animation", options.animation,
                       title +
                           " files hold one motion; only FBX, glTF and Collada files hold "
                           "several animations");
  }
  const bool array = format == MotionFormat::kNpy || format == MotionFormat::kNpz;
  if (!options.skeleton.empty() && !array) {
    throw RequestError("skeleton", options.skeleton,
                       title + " files carry their skeleton; only .npy and .npz arrays need one");
  }
  if (!options.array.empty() && format != MotionFormat::kNpz)
    throw RequestError("array", options.array, "only .npz archives hold several arrays");
  if (options.fps && !(*options.fps > 0 && std::isfinite(*options.fps)))
    throw RequestError("fps", std::to_string(*options.fps), "a frame rate must be positive");
}

// `describe`: only what describe_motion needs (a BVH's sampled frames).
SourceMotion read_source(const std::string& path, const LoadOptions& options,
                         std::vector<std::string>* warnings, bool describe = false) {
  const MotionFormat format = format_of(path, options);
  check_options_apply(format, options);
  SourceMotion source;
  source.about.format = std::string(format_title(format));
  switch (format) {
    case MotionFormat::kAuto:
    case MotionFormat::kBvh: {
      source.about.reader = "dyncomic BVH reader";
      Motion motion;
      if (describe) {
        BvhSample sample =
            read_bvh_sample_file(path, kAnalysisFrames, warnings, BvhReadOptions{options.fps});
        motion = std::move(sample.motion);
        source.sampled_from = sample.frame_count;
      } else {
        motion = read_bvh_file(path, warnings, BvhReadOptions{options.fps});
      }
      source.about.channels = motion.skeleton.channel_count;
      if (motion.frame_count == 0) {
        source.skeleton_only = true;
        source.no_frames_at = {path, motion.frames_line, 0};
        source.poses = rest_pose(motion);
      } else {
        source.motion = std::move(motion);
      }
      break;
    }
    case MotionFormat::kFbx:
    case MotionFormat::kGltf:
    case MotionFormat::kCollada: {
      SceneReadOptions scene_options;
      scene_options.format = format;
      scene_options.fps = options.fps;
      scene_options.animation = options.animation;
      SceneMotion scene = read_scene_file(path, scene_options, warnings);
      source.about.reader = scene.reader;
      source.about.animations = std::move(scene.animations);
      source.about.animation_index = scene.animation_index;
      source.skeleton_only = !scene.has_animation;
      source.no_frames_at = {path, 0, 0};
      source.poses = std::move(scene.poses);
      break;
    }
    case MotionFormat::kNpy:
    case MotionFormat::kNpz: {
      const ArraySkeleton skeleton = find_skeleton(options.skeleton);
      const JointArray array = format == MotionFormat::kNpy
                                   ? read_npy_file(path, warnings)
                                   : read_npz_file(path, options.array, warnings);
      source.about.reader = format == MotionFormat::kNpy ? "xtensor xnpy" : "libzip + xtensor xnpy";
      source.about.skeleton = skeleton.name;
      source.about.array = array.name;
      if (array.joints != skeleton.joints.size()) {
        throw RequestError("skeleton", skeleton.name,
                           path + (array.name.empty() ? "" : " (" + array.name + ")") + " holds " +
                               std::to_string(array.joints) + " joints per frame, the skeleton " +
                               std::to_string(skeleton.joints.size()));
      }
      const std::optional<double> fps = options.fps ? options.fps : skeleton.fps;
      if (!fps) {
        throw RequestError("fps", "",
                           path + " holds positions without a frame rate, and skeleton '" +
                               skeleton.name + "' sets none: give one (HumanML3D is 20 fps)");
      }
      source.poses = poses_from_positions(path, skeleton.joints, skeleton.parents, {}, array.frames,
                                          array.values, 1.0 / *fps);
      source.file_up = skeleton.up;
      break;
    }
    case MotionFormat::kPosesJson: {
      source.about.reader = "dyncomic poses JSON reader (nlohmann-json)";
      PosesFile file = read_poses_json_file(path, options.fps, warnings);
      source.poses = std::move(file.poses);
      source.file_up = file.up;
      break;
    }
  }
  // The BVH reader stops at the joint over the limit, with its line; the
  // other formats are judged here, before any analysis.
  if (source.poses.joint_count() > kMaxJoints) {
    throw InputError({path, 0, 0}, std::to_string(source.poses.joint_count()) +
                                       " joints: more than " + std::to_string(kMaxJoints) +
                                       " (end sites included), the most one motion may hold");
  }
  return source;
}

}  // namespace

LoadedMotion load_motion(const std::string& path, const LoadOptions& options) {
  LoadedMotion loaded;
  SourceMotion source = read_source(path, options, &loaded.warnings);
  if (source.skeleton_only)
    throw InputError(source.no_frames_at,
                     "the motion has no frames (the file holds a skeleton only)");
  Poses poses = source.motion ? compute_world_positions(*source.motion) : std::move(source.poses);
  source.motion.reset();
  std::optional<FrameRange> range;
  if (options.first_frame || options.last_frame)
    range = frame_selection(options, poses.frame_count);
  // The up axis and body height are judged on the whole motion, so a
  // selection is seen the same way as the motion it is cut from.
  if (options.space == PoseSpace::kNormalized)
    poses = normalize_poses(std::move(poses), options.up ? options.up : source.file_up);
  else if (const auto up = options.up ? options.up : source.file_up)
    poses.file_up = *up;
  if (range) poses = select_frames(std::move(poses), *range);
  loaded.poses = std::move(poses);
  return loaded;
}

MotionSummary describe_motion(const std::string& path, const LoadOptions& options) {
  std::vector<std::string> warnings;
  SourceMotion source = read_source(path, options, &warnings, /*describe=*/true);
  MotionSummary summary = std::move(source.about);
  summary.warnings = std::move(warnings);
  Poses poses;
  if (source.motion) {
    // Up axis, height and helper links are judged on evenly spaced frames
    // (frame_sampling.h), so the BVH reader kept only those.
    poses = compute_world_positions(*source.motion);
    summary.frame_count = source.sampled_from.value_or(source.motion->frame_count);
    summary.frame_time = source.motion->frame_time;
  } else {
    poses = std::move(source.poses);
    summary.frame_count = source.skeleton_only ? 0 : poses.frame_count;
    summary.frame_time = source.skeleton_only ? 0 : poses.frame_time;
  }
  poses = normalize_poses(std::move(poses), options.up ? options.up : source.file_up);

  summary.file = path;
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
  summary.up = poses.file_up;
  summary.up_from_option = options.up.has_value();
  summary.body_height = poses.body_height;
  summary.unit_guess = poses.unit_guess;
  return summary;
}

}  // namespace dyncomic
