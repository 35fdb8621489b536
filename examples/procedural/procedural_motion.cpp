// A procedurally animated stick figure, written as BVH.
//
// The figure is a 25-joint humanoid in centimetres, y-up, facing +z in its
// rest pose (a T-pose). It walks a path on the floor with a simple gait
// (hip and knee flexion, counter-swinging arms, a slight bob and sway), then
// stops and performs an action: it waves with its right hand and finishes
// with a small hop. Joints use different rotation orders on purpose, as real
// files do.
#include "procedural/procedural_motion.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

namespace dyncomic::examples {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDegrees = 180.0 / kPi;

// Gait: about 1.3 m/s with 1.1 s strides, a typical adult walk.
constexpr double kWalkSpeed = 130.0;    // cm/s
constexpr double kStrideSeconds = 1.1;  // one full gait cycle (two steps)
constexpr double kHipHeight = 95.0;     // cm, standing
constexpr double kArmsDown = 75.0;      // degrees from the T-pose down to the sides

struct JointSpec {
  const char* name;
  int parent;
  double offset[3];
  const char* channels;  // "" for none
  bool end_site;
  double end[3];
};

// Depth first, parents before children. Indices are used below.
enum : int {
  kHips,
  kSpine,
  kChest,
  kNeck,
  kHead,
  kLeftShoulder,
  kLeftArm,
  kLeftForeArm,
  kLeftHand,
  kRightShoulder,
  kRightArm,
  kRightForeArm,
  kRightHand,
  kLeftUpLeg,
  kLeftLeg,
  kLeftFoot,
  kLeftToe,
  kRightUpLeg,
  kRightLeg,
  kRightFoot,
  kRightToe,
  kJointCount
};

constexpr const char* kRootChannels = "Xposition Yposition Zposition Yrotation Xrotation Zrotation";
constexpr const char* kSpineChannels = "Zrotation Xrotation Yrotation";
constexpr const char* kArmChannels = "Xrotation Zrotation Yrotation";
constexpr const char* kLegChannels = "Xrotation Yrotation Zrotation";

const std::array<JointSpec, kJointCount> kSkeleton{{
    {"Hips", -1, {0, 0, 0}, kRootChannels, false, {}},
    {"Spine", kHips, {0, 10, 0}, kSpineChannels, false, {}},
    {"Chest", kSpine, {0, 18, 0}, kSpineChannels, false, {}},
    {"Neck", kChest, {0, 22, 0}, kSpineChannels, false, {}},
    {"Head", kNeck, {0, 10, 0}, kSpineChannels, true, {0, 18, 2}},
    {"LeftShoulder", kChest, {4, 18, 0}, kSpineChannels, false, {}},
    {"LeftArm", kLeftShoulder, {14, 0, 0}, kArmChannels, false, {}},
    {"LeftForeArm", kLeftArm, {28, 0, 0}, kArmChannels, false, {}},
    {"LeftHand", kLeftForeArm, {25, 0, 0}, kArmChannels, true, {18, 0, 0}},
    {"RightShoulder", kChest, {-4, 18, 0}, kSpineChannels, false, {}},
    {"RightArm", kRightShoulder, {-14, 0, 0}, kArmChannels, false, {}},
    {"RightForeArm", kRightArm, {-28, 0, 0}, kArmChannels, false, {}},
    {"RightHand", kRightForeArm, {-25, 0, 0}, kArmChannels, true, {-18, 0, 0}},
    {"LeftUpLeg", kHips, {9, -4, 0}, kLegChannels, false, {}},
    {"LeftLeg", kLeftUpLeg, {0, -43, 0}, kLegChannels, false, {}},
    {"LeftFoot", kLeftLeg, {0, -42, 0}, kLegChannels, false, {}},
    {"LeftToe", kLeftFoot, {0, -6, 13}, kLegChannels, true, {0, 0, 7}},
    {"RightUpLeg", kHips, {-9, -4, 0}, kLegChannels, false, {}},
    {"RightLeg", kRightUpLeg, {0, -43, 0}, kLegChannels, false, {}},
    {"RightFoot", kRightLeg, {0, -42, 0}, kLegChannels, false, {}},
    {"RightToe", kRightFoot, {0, -6, 13}, kLegChannels, true, {0, 0, 7}},
}};

// Per frame: root position (cm) and, per joint, the three rotation angles
// (degrees) in the order its CHANNELS line lists them.
struct FramePose {
  double root[3] = {0, 0, 0};
  double angles[kJointCount][3] = {};
};

// Sets a joint's rotation from named angles, placed in its channel order.
void set_rotation(FramePose& pose, int joint, double x, double y, double z) {
  const std::string order = kSkeleton[joint].channels;
  const std::string_view rotations = joint == kHips ? std::string_view(order).substr(30) : order;
  int slot = 0;
  for (char axis : rotations) {
    if (axis != 'X' && axis != 'Y' && axis != 'Z') continue;
    pose.angles[joint][slot++] = axis == 'X' ? x : axis == 'Y' ? y : z;
  }
}

// Where the root is after walking `distance` cm along the path, and its
// heading (radians about +y, 0 = facing +z).
void path_point(const ProceduralMotionSpec& spec, double distance, double& x, double& z,
                double& heading) {
  const double radius = spec.radius * 100.0;
  switch (spec.path) {
    case WalkPath::kStraight:
    case WalkPath::kStandStill:
      x = 0;
      z = distance;
      heading = 0;
      return;
    case WalkPath::kCircle: {
      // Counter-clockwise seen from above, starting at the origin facing +z.
      const double angle = distance / radius;
      x = radius * (1 - std::cos(angle));
      z = radius * std::sin(angle);
      heading = angle;
      return;
    }
    case WalkPath::kSpiral: {
      // An Archimedean spiral opening outwards from half the radius to 1.5×.
      double angle = 0, r = 0.5 * radius, walked = 0;
      const double growth = radius / (2 * kPi);  // cm of radius per radian
      while (walked < distance) {
        const double step = std::min(1.0, distance - walked);
        angle += step / std::hypot(r, growth);
        r = 0.5 * radius + growth * angle;
        walked += step;
      }
      x = 0.5 * radius - r * std::cos(angle);
      z = r * std::sin(angle);
      // Tangent of (x(θ), z(θ)).
      const double dx = -growth * std::cos(angle) + r * std::sin(angle);
      const double dz = growth * std::sin(angle) + r * std::cos(angle);
      heading = std::atan2(dx, dz);
      return;
    }
  }
}

FramePose walk_pose(const ProceduralMotionSpec& spec, double t) {
  FramePose pose;
  const bool walking = spec.path != WalkPath::kStandStill;
  const double phase = 2 * kPi * t / kStrideSeconds;
  const double amount = walking ? 1.0 : 0.0;
  double x = 0, z = 0, heading = 0;
  path_point(spec, walking ? kWalkSpeed * t : 0.0, x, z, heading);
  pose.root[0] = x;
  pose.root[1] = kHipHeight - amount * 2.5 * std::cos(2 * phase);  // bob twice per stride
  pose.root[2] = z;
  set_rotation(pose, kHips, 0, heading * kDegrees, amount * 3 * std::sin(phase));
  set_rotation(pose, kSpine, amount * 4, 0, -amount * 2 * std::sin(phase));
  set_rotation(pose, kChest, 0, -amount * 6 * std::sin(phase), 0);
  set_rotation(pose, kNeck, -amount * 3, 0, 0);
  set_rotation(pose, kHead, 0, amount * 4 * std::sin(phase), 0);
  // Legs: hip flexion (negative x swings the leg forward), knee flexion in
  // the swing phase, ankle roll; the right leg half a cycle later.
  for (int side = 0; side < 2; ++side) {
    const double p = phase + side * kPi;
    const int up = side == 0 ? kLeftUpLeg : kRightUpLeg;
    set_rotation(pose, up, -amount * 24 * std::sin(p), 0, 0);
    set_rotation(pose, up + 1, amount * (8 + 30 * std::max(0.0, std::sin(p + 0.6 * kPi))), 0, 0);
    set_rotation(pose, up + 2, amount * (-6 * std::sin(p)), 0, 0);
    set_rotation(pose, up + 3, amount * 10 * std::max(0.0, -std::sin(p)), 0, 0);
  }
  // Arms hang at the sides and swing against the legs.
  for (int side = 0; side < 2; ++side) {
    const double sign = side == 0 ? 1.0 : -1.0;
    const int arm = side == 0 ? kLeftArm : kRightArm;
    const double swing = amount * 20 * std::sin(phase + (side == 0 ? 0.0 : kPi));
    set_rotation(pose, arm, swing, 0, -sign * kArmsDown);
    // Elbow flexion bends the forearm forward: about the arm's own y axis.
    set_rotation(pose, arm + 1, 0, -sign * amount * (12 + 8 * std::sin(phase + side * kPi)), 0);
  }
  return pose;
}

// After the walk: raise the right hand and wave (first 60 %), then a small
// hop with the arms coming down (the rest).
FramePose action_target(const ProceduralMotionSpec& spec, double walk_end, double t,
                        double length) {
  // Stand where the walk ended, facing the same way, in a neutral stance.
  const FramePose walked = walk_pose(spec, walk_end);
  double x = 0, z = 0, heading = 0;
  path_point(spec, spec.path == WalkPath::kStandStill ? 0.0 : kWalkSpeed * walk_end, x, z, heading);
  FramePose still;
  still.root[0] = walked.root[0];
  still.root[1] = kHipHeight;
  still.root[2] = walked.root[2];
  set_rotation(still, kHips, 0, heading * kDegrees, 0);
  for (int side = 0; side < 2; ++side) {
    const double sign = side == 0 ? 1.0 : -1.0;
    set_rotation(still, side == 0 ? kLeftArm : kRightArm, 0, 0, -sign * kArmsDown);
  }
  const double wave_part = 0.6 * length;
  if (t < wave_part) {
    const double u = t / wave_part;
    const double raise = std::sin(std::min(1.0, u * 4) * kPi / 2);  // raise in the first quarter
    const double lower = std::sin(std::clamp((1 - u) * 5, 0.0, 1.0) * kPi / 2);  // lower at the end
    const double up = std::min(raise, lower);
    // Right arm from down at the side (+75° about z) up beside the head (−60°).
    set_rotation(still, kRightArm, 0, 0, kArmsDown - up * (kArmsDown + 60));
    set_rotation(still, kRightForeArm, 0, 0, -up * (25 + 30 * std::sin(2 * kPi * 2.0 * t)));
    set_rotation(still, kHead, 0, -up * 10, up * 5);
    return still;
  }
  // The hop: crouch, push off, fly, land in a crouch, stand.
  const double u = (t - wave_part) / (length - wave_part);  // 0..1
  const double crouch =
      std::exp(-std::pow((u - 0.2) / 0.1, 2)) + std::exp(-std::pow((u - 0.8) / 0.1, 2));
  const double flight = u > 0.35 && u < 0.65 ? std::sin((u - 0.35) / 0.3 * kPi) : 0.0;
  still.root[1] = kHipHeight - 18 * crouch + 28 * flight;
  for (int side = 0; side < 2; ++side) {
    const int up = side == 0 ? kLeftUpLeg : kRightUpLeg;
    set_rotation(still, up, -45 * crouch - 15 * flight, 0, 0);
    set_rotation(still, up + 1, 80 * crouch + 25 * flight, 0, 0);
    set_rotation(still, up + 2, -35 * crouch + 20 * flight, 0, 0);
    const double sign = side == 0 ? 1.0 : -1.0;
    set_rotation(still, side == 0 ? kLeftArm : kRightArm, -40 * crouch + 30 * flight, 0,
                 -sign * (kArmsDown - 60 * flight));
  }
  set_rotation(still, kSpine, 25 * crouch, 0, 0);
  return still;
}

// The action, eased in from the last walking pose over kSettleSeconds so
// that no joint jumps between two frames.
constexpr double kSettleSeconds = 0.4;

FramePose action_pose(const ProceduralMotionSpec& spec, double walk_end, double t, double length) {
  FramePose pose = action_target(spec, walk_end, t, length);
  if (t >= kSettleSeconds || spec.path == WalkPath::kStandStill) return pose;
  const FramePose from = walk_pose(spec, walk_end);
  const double u = t / kSettleSeconds;
  const double w = u * u * (3 - 2 * u);  // smoothstep
  for (int a = 0; a < 3; ++a) pose.root[a] = from.root[a] + w * (pose.root[a] - from.root[a]);
  for (int j = 0; j < kJointCount; ++j)
    for (int a = 0; a < 3; ++a)
      pose.angles[j][a] = from.angles[j][a] + w * (pose.angles[j][a] - from.angles[j][a]);
  return pose;
}

void append(std::string& out, const char* format, double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, format, value);
  out += buffer;
}

}  // namespace

std::string procedural_bvh(const ProceduralMotionSpec& spec) {
  std::string out = "HIERARCHY\n";
  // The hierarchy, depth first.
  std::vector<int> open;
  auto indent = [&](std::size_t depth) { out.append(depth, '\t'); };
  for (int j = 0; j < kJointCount; ++j) {
    const JointSpec& joint = kSkeleton[j];
    while (!open.empty() && open.back() != joint.parent) {
      open.pop_back();
      indent(open.size());
      out += "}\n";
    }
    indent(open.size());
    out += (joint.parent < 0 ? "ROOT " : "JOINT ");
    out += joint.name;
    out += "\n";
    indent(open.size());
    out += "{\n";
    indent(open.size() + 1);
    out += "OFFSET";
    for (double v : joint.offset) append(out, " %.2f", v);
    out += "\n";
    indent(open.size() + 1);
    const int count = joint.parent < 0 ? 6 : 3;
    out += "CHANNELS " + std::to_string(count) + " " + joint.channels + "\n";
    open.push_back(j);
    if (joint.end_site) {
      indent(open.size());
      out += "End Site\n";
      indent(open.size());
      out += "{\n";
      indent(open.size() + 1);
      out += "OFFSET";
      for (double v : joint.end) append(out, " %.2f", v);
      out += "\n";
      indent(open.size());
      out += "}\n";
    }
  }
  while (!open.empty()) {
    open.pop_back();
    indent(open.size());
    out += "}\n";
  }

  const int walk_frames = static_cast<int>(std::lround(spec.walk_seconds * spec.frame_rate));
  const int action_frames = static_cast<int>(std::lround(spec.action_seconds * spec.frame_rate));
  const double frame_time = 1.0 / spec.frame_rate;
  out += "MOTION\nFrames: " + std::to_string(walk_frames + action_frames) + "\n";
  append(out, "Frame Time: %.7f\n", frame_time);
  const double walk_end = walk_frames > 0 ? (walk_frames - 1) * frame_time : 0.0;
  for (int f = 0; f < walk_frames + action_frames; ++f) {
    const FramePose pose = f < walk_frames
                               ? walk_pose(spec, f * frame_time)
                               : action_pose(spec, walk_end, (f - walk_frames + 1) * frame_time,
                                             action_frames * frame_time);
    for (int a = 0; a < 3; ++a) append(out, a == 0 ? "%.3f" : " %.3f", pose.root[a]);
    for (int j = 0; j < kJointCount; ++j)
      for (int a = 0; a < 3; ++a) append(out, " %.3f", pose.angles[j][a]);
    out += "\n";
  }
  return out;
}

}  // namespace dyncomic::examples
