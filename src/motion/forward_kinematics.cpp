// Forward kinematics with Eigen (docs/motion.md, "Forward kinematics").
#include "dyncomic/motion/forward_kinematics.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <numbers>
#include <thread>

#include <Eigen/Geometry>

#include "dyncomic/common/error.h"
#include "dyncomic/motion/frame_sampling.h"

namespace dyncomic {
namespace {

// Poses beyond this many joint positions (about 1.5 GB of doubles) are
// refused rather than allocated: no real capture comes near it (an hour at
// 120 fps of a 100-joint skeleton is 43 million), a crafted file can.
constexpr std::size_t kMaxPositions = std::size_t{64} << 20;

// A link is a bone when its length stays within this fraction of its mean
// over the motion (real captures print 5–6 significant digits, so their
// bones vary by ~1e-5); Bandai's joint_Root→Hips link changes by metres.
constexpr double kRigidTolerance = 1e-3;
// A link shorter than this fraction of the median link is a point (CMU's
// zero LHipJoint offsets, Bandai's zero end sites, Character Creator's
// 0.0002 cm twist links), not a bone.
constexpr double kDegenerateFraction = 1e-3;

// Frames per thread below which threads cost more than they save.
constexpr std::size_t kFramesPerThread = 512;

// What forward kinematics needs of one joint, resolved once.
struct JointStep {
  int parent = -1;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  std::array<int, 3> position_value{-1, -1, -1};   // value index per axis, -1: use the OFFSET
  std::array<std::pair<int, int>, 6> rotations{};  // (axis, value index) in listed order
  int rotation_count = 0;
};

std::vector<JointStep> plan_steps(const Skeleton& skeleton) {
  std::vector<JointStep> steps(skeleton.joints.size());
  for (std::size_t j = 0; j < steps.size(); ++j) {
    const Joint& joint = skeleton.joints[j];
    JointStep& step = steps[j];
    step.parent = joint.parent;
    step.offset = joint.offset;
    for (std::size_t c = 0; c < joint.channels.size(); ++c) {
      const int value = joint.first_channel + static_cast<int>(c);
      switch (joint.channels[c]) {
        case Channel::kXposition:
          step.position_value[0] = value;
          break;
        case Channel::kYposition:
          step.position_value[1] = value;
          break;
        case Channel::kZposition:
          step.position_value[2] = value;
          break;
        case Channel::kXrotation:
          step.rotations[step.rotation_count++] = {0, value};
          break;
        case Channel::kYrotation:
          step.rotations[step.rotation_count++] = {1, value};
          break;
        case Channel::kZrotation:
          step.rotations[step.rotation_count++] = {2, value};
          break;
      }
    }
  }
  return steps;
}

// world ← world · R_axis(angle): an elementary rotation only mixes two columns.
void rotate_columns(Eigen::Matrix3d& world, int axis, double degrees) {
  const double radians = degrees * (std::numbers::pi / 180.0);
  const double c = std::cos(radians), s = std::sin(radians);
  const int a = (axis + 1) % 3, b = (axis + 2) % 3;  // x: (y, z), y: (z, x), z: (x, y)
  const Eigen::Vector3d ca = world.col(a), cb = world.col(b);
  world.col(a) = c * ca + s * cb;
  world.col(b) = c * cb - s * ca;
}

// Positions of all joints for one frame. Rotations compose intrinsically in
// listed order (R = R1·R2·R3, as three.js, Blender and bvh11 do); position
// channels replace the OFFSET components they name (Blender, Assimp,
// MotionBuilder), and translate before the joint rotates.
void pose_frame(const std::vector<JointStep>& steps, std::span<const double> values,
                Eigen::Vector3d* positions, std::vector<Eigen::Matrix3d>& world) {
  for (std::size_t j = 0; j < steps.size(); ++j) {
    const JointStep& step = steps[j];
    Eigen::Vector3d local = step.offset;
    for (int axis = 0; axis < 3; ++axis)
      if (step.position_value[axis] >= 0) local[axis] = values[step.position_value[axis]];
    Eigen::Matrix3d& rotation = world[j];
    if (step.parent < 0) {
      positions[j] = local;
      rotation.setIdentity();
    } else {
      const auto parent = static_cast<std::size_t>(step.parent);
      positions[j] = positions[parent] + world[parent] * local;
      rotation = world[parent];
    }
    for (int r = 0; r < step.rotation_count; ++r)
      rotate_columns(rotation, step.rotations[r].first, values[step.rotations[r].second]);
  }
}

}  // namespace

void mark_bones(Poses& poses) {
  const int joints = poses.joint_count();
  std::vector<double> min_length(joints, std::numeric_limits<double>::infinity());
  std::vector<double> max_length(joints, 0.0), sum_length(joints, 0.0);
  const std::vector<int> frames = sample_frames(poses.frame_count, kAnalysisFrames);
  for (int f : frames) {
    for (int j = 0; j < joints; ++j) {
      const int parent = poses.parents[j];
      if (parent < 0) continue;
      const double length = (poses.at(f, j) - poses.at(f, parent)).norm();
      min_length[j] = std::min(min_length[j], length);
      max_length[j] = std::max(max_length[j], length);
      sum_length[j] += length;
    }
  }
  std::vector<double> means;
  for (int j = 0; j < joints; ++j)
    if (poses.parents[j] >= 0) means.push_back(sum_length[j] / static_cast<double>(frames.size()));
  double median = 0;
  if (!means.empty()) {
    std::nth_element(means.begin(), means.begin() + static_cast<std::ptrdiff_t>(means.size() / 2),
                     means.end());
    median = means[means.size() / 2];
  }
  poses.is_bone.assign(static_cast<std::size_t>(joints), 0);
  poses.is_helper_link.assign(static_cast<std::size_t>(joints), 0);
  for (int j = 0; j < joints; ++j) {
    if (poses.parents[j] < 0 || frames.empty()) continue;
    const double mean = sum_length[j] / static_cast<double>(frames.size());
    const bool degenerate = mean <= kDegenerateFraction * median;
    const bool rigid = max_length[j] - min_length[j] <= kRigidTolerance * mean;
    poses.is_bone[j] = !degenerate && rigid;
    poses.is_helper_link[j] = !rigid;
  }
}

namespace {

void check_size(const Motion& motion, std::size_t frames) {
  const std::size_t joints = motion.skeleton.joints.size();
  if (joints > 0 && frames > kMaxPositions / joints) {
    throw InputError({motion.source, 0, 0}, "too large: " + std::to_string(frames) + " frames of " +
                                                std::to_string(joints) +
                                                " joints exceed the limit of " +
                                                std::to_string(kMaxPositions) + " joint positions");
  }
}

}  // namespace

Poses compute_world_positions(const Motion& motion, std::span<const int> frames) {
  const Skeleton& skeleton = motion.skeleton;
  const std::size_t joints = skeleton.joints.size();
  check_size(motion, frames.size());
  Poses poses;
  poses.source = motion.source;
  poses.frame_count = static_cast<int>(frames.size());
  poses.frame_time = motion.frame_time;
  int subject = -1;
  for (const Joint& joint : skeleton.joints) {
    poses.joint_names.push_back(joint.name);
    poses.parents.push_back(joint.parent);
    poses.is_end_site.push_back(joint.is_end_site);
    if (joint.parent < 0) ++subject;
    poses.subject.push_back(subject);
  }
  poses.positions.resize(frames.size() * joints);

  const std::vector<JointStep> steps = plan_steps(skeleton);
  auto pose_range = [&](std::size_t begin, std::size_t end) {
    std::vector<Eigen::Matrix3d> world(joints);
    for (std::size_t i = begin; i < end; ++i) {
      assert(frames[i] >= 0 && frames[i] < motion.frame_count);
      pose_frame(steps, motion.frame(frames[i]), poses.positions.data() + i * joints, world);
    }
  };
  // Frames are independent: split them over the cores (the result does not
  // depend on the split).
  const std::size_t hardware = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t threads = std::clamp<std::size_t>(frames.size() / kFramesPerThread, 1,
                                                      std::min<std::size_t>(hardware, 8));
  if (threads == 1) {
    pose_range(0, frames.size());
  } else {
    std::vector<std::jthread> workers;
    const std::size_t chunk = (frames.size() + threads - 1) / threads;
    for (std::size_t t = 0; t < threads; ++t) {
      const std::size_t begin = t * chunk, end = std::min(frames.size(), begin + chunk);
      if (begin < end) workers.emplace_back(pose_range, begin, end);
    }
  }
  mark_bones(poses);
  return poses;
}

Poses compute_world_positions(const Motion& motion) {
  check_size(motion, static_cast<std::size_t>(motion.frame_count));
  std::vector<int> all(static_cast<std::size_t>(motion.frame_count));
  for (int f = 0; f < motion.frame_count; ++f) all[static_cast<std::size_t>(f)] = f;
  return compute_world_positions(motion, all);
}

}  // namespace dyncomic
