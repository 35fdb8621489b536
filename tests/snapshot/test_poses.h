// Poses for the snapshot and tree tests: hand-made skeletons with known
// answers, the project's procedural figure, and real motions.
#pragma once

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "dyncomic/motion/poses.h"

#include "procedural/procedural_motion.h"
#include "support/motion_files.h"

namespace dyncomic::testing {

// A skeleton of `names` with `parents` (parents[j] < j), every non-root link a
// bone, `frame_count` frames of `frame_time` seconds, all positions zero,
// normalised (y-up) with the given body height. Fill positions with at().
inline Poses blank_poses(std::vector<std::string> names, std::vector<int> parents, int frame_count,
                         double frame_time = 1.0 / 60, double body_height = 1.7) {
  Poses poses;
  poses.source = "synthetic";
  const auto joints = names.size();
  poses.joint_names = std::move(names);
  poses.parents = std::move(parents);
  poses.is_end_site.assign(joints, 0);
  poses.is_bone.assign(joints, 0);
  for (std::size_t j = 0; j < joints; ++j) poses.is_bone[j] = poses.parents[j] >= 0;
  poses.subject.assign(joints, 0);
  poses.frame_count = frame_count;
  poses.frame_time = frame_time;
  poses.positions.assign(static_cast<std::size_t>(frame_count) * joints, Eigen::Vector3d::Zero());
  poses.y_up = true;
  poses.body_height = body_height;
  return poses;
}

inline Eigen::Vector3d& position(Poses& poses, int f, int j) {
  return poses.positions[static_cast<std::size_t>(f) * poses.joint_names.size() +
                         static_cast<std::size_t>(j)];
}

// A 10-joint stick figure standing at `root` facing +z, arms spread by
// `arm_spread` (radians from hanging down), in metres (body height 1.7).
//   0 hips, 1 spine, 2 head, 3/4 left arm (elbow, hand), 5/6 right arm,
//   7/8 left leg (knee, foot), 9 right foot (straight leg).
inline std::vector<std::string> figure_names() {
  return {"hips",    "spine",  "head",   "l_elbow", "l_hand",
          "r_elbow", "r_hand", "l_knee", "l_foot",  "r_foot"};
}
inline std::vector<int> figure_parents() { return {-1, 0, 1, 1, 3, 1, 5, 0, 7, 0}; }
inline void set_figure(Poses& poses, int f, const Eigen::Vector3d& root, double arm_spread,
                       double knee_lift = 0.0) {
  const Eigen::Vector3d shoulder = root + Eigen::Vector3d(0, 0.5, 0);
  position(poses, f, 0) = root;
  position(poses, f, 1) = shoulder;
  position(poses, f, 2) = root + Eigen::Vector3d(0, 0.75, 0);
  const Eigen::Vector3d left(std::sin(arm_spread), -std::cos(arm_spread), 0);
  const Eigen::Vector3d right(-std::sin(arm_spread), -std::cos(arm_spread), 0);
  position(poses, f, 3) = shoulder + 0.3 * left;
  position(poses, f, 4) = shoulder + 0.6 * left;
  position(poses, f, 5) = shoulder + 0.3 * right;
  position(poses, f, 6) = shoulder + 0.6 * right;
  const Eigen::Vector3d thigh(0.1, -std::cos(knee_lift), std::sin(knee_lift));
  position(poses, f, 7) = root + 0.45 * thigh;
  position(poses, f, 8) = root + 0.45 * thigh + Eigen::Vector3d(0, -0.45, 0);
  position(poses, f, 9) = root + Eigen::Vector3d(-0.1, -0.9, 0);
}

// The project's procedural figure walking along `path` for `seconds`.
inline Poses procedural_walk(examples::WalkPath path, double seconds, double radius = 2.0) {
  examples::ProceduralMotionSpec spec;
  spec.path = path;
  spec.walk_seconds = seconds;
  spec.radius = radius;
  return load_poses_from_text(examples::procedural_bvh(spec), "procedural.bvh");
}

}  // namespace dyncomic::testing
