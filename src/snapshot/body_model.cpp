#include "dyncomic/snapshot/body_model.h"

#include <algorithm>
#include <cctype>
#include <limits>
#include <string>

#include <Eigen/Geometry>

#include "dyncomic/common/ascii.h"
#include "dyncomic/motion/normalize.h"
#include "dyncomic/snapshot/frame_subsample.h"

namespace dyncomic {
namespace {

// Frames the floor is judged on: enough to see every stretch of a long
// capture, cheap enough to recompute for every picture.
constexpr int kFloorFrames = 2048;

bool is_bone(const Poses& poses, int j) {
  return j < static_cast<int>(poses.is_bone.size()) && poses.is_bone[j] != 0 &&
         poses.parents[j] >= 0;
}

// Below this length (body heights) the trunk's left-right axis is too short
// to say which way it faces (a rig whose left and right roots coincide).
constexpr double kMinShoulderSpanFraction = 0.02;

// A subject's head: one of its joints (not an end site) named "head",
// preferring the shortest such name ("Head" over "HeadTop_End"), then the
// first in file order.
int find_head(const Poses& poses, const std::vector<std::uint8_t>& on_body,
              const std::vector<int>& joint_subject, int subject) {
  int best = -1;
  for (int j = 0; j < poses.joint_count(); ++j) {
    if (!on_body[j] || joint_subject[j] != subject) continue;
    if (j < static_cast<int>(poses.is_end_site.size()) && poses.is_end_site[j]) continue;
    const std::string name = ascii_lower(poses.joint_names[j]);
    if (name.find("head") == std::string::npos) continue;
    if (best < 0 || poses.joint_names[j].size() < poses.joint_names[best].size()) best = j;
  }
  return best;
}

}  // namespace

BodyModel make_body_model(const Poses& poses) {
  require_normalized(poses);
  const int joints = poses.joint_count();
  BodyModel body;

  std::vector<double> mass(joints, 0.0);
  std::vector<std::uint8_t> on_body(joints, 0);
  double total = 0;
  for (int j = 0; j < joints; ++j) {
    if (!is_bone(poses, j)) continue;
    const int p = poses.parents[j];
    const double length = (poses.at(0, j) - poses.at(0, p)).norm();
    mass[j] += 0.5 * length;
    mass[p] += 0.5 * length;
    total += length;
    on_body[j] = on_body[p] = 1;
  }

  for (int j = 0; j < joints; ++j) {
    if (!on_body[j]) continue;
    body.points.push_back(j);
    body.weights.push_back(total > 0 ? mass[j] / total : 0.0);
    const int subject = j < static_cast<int>(poses.subject.size()) ? poses.subject[j] : 0;
    body.point_subject.push_back(subject);
  }
  // A skeleton without a single bone (one joint, or every link a helper):
  // fall back to all joints, equally weighted, so the method still runs.
  if (body.points.empty()) {
    for (int j = 0; j < joints; ++j) {
      body.points.push_back(j);
      body.weights.push_back(1.0 / joints);
      body.point_subject.push_back(j < static_cast<int>(poses.subject.size()) ? poses.subject[j]
                                                                              : 0);
      on_body[j] = 1;
    }
  }
  // Renumber subjects 0.. in order of first appearance.
  std::vector<int> seen;
  const auto number_of = [&](int s) {
    auto it = std::find(seen.begin(), seen.end(), s);
    if (it == seen.end()) return -1;
    return static_cast<int>(it - seen.begin());
  };
  for (int& s : body.point_subject) {
    if (number_of(s) < 0) seen.push_back(s);
    s = number_of(s);
  }
  body.subject_count = std::max<int>(1, static_cast<int>(seen.size()));
  body.joint_subject.assign(static_cast<std::size_t>(joints), -1);
  body.joint_side.assign(static_cast<std::size_t>(joints), BodySide::kCentre);
  for (int j = 0; j < joints; ++j) {
    const int file_subject = j < static_cast<int>(poses.subject.size()) ? poses.subject[j] : 0;
    if (on_body[j]) body.joint_subject[j] = number_of(file_subject);
    const BodySide own = side_from_name(poses.joint_names[j]);
    const int p = poses.parents[j];
    body.joint_side[j] = own != BodySide::kCentre ? own
                         : p >= 0                 ? body.joint_side[p]
                                                  : BodySide::kCentre;
  }

  body.subjects.resize(static_cast<std::size_t>(body.subject_count));
  body.head_radius = kHeadRadiusFraction * poses.body_height;
  for (int s = 0; s < body.subject_count; ++s) {
    SubjectBody& subject = body.subjects[s];
    subject.head = find_head(poses, on_body, body.joint_subject, s);
    if (subject.head >= 0) subject.head_base = poses.parents[subject.head];
  }

  // The floor: kFloorPercentile of the per-frame lowest body point.
  {
    std::vector<double> lowest;
    for (int f : evenly_spaced_frames({0, poses.frame_count - 1}, kFloorFrames)) {
      double low = std::numeric_limits<double>::infinity();
      for (int j : body.points) low = std::min(low, poses.at(f, j).y());
      lowest.push_back(low);
    }
    const auto k =
        static_cast<std::size_t>(kFloorPercentile * static_cast<double>(lowest.size() - 1));
    std::nth_element(lowest.begin(), lowest.begin() + static_cast<std::ptrdiff_t>(k), lowest.end());
    body.floor_height = lowest[k];
  }

  // Bones inside a head (everything below the head joint) are covered by
  // the head disc; drawing them would scribble a face rig over it.
  std::vector<std::uint8_t> in_head(joints, 0);
  for (const SubjectBody& subject : body.subjects) {
    if (subject.head < 0) continue;
    for (int j = subject.head + 1; j < joints; ++j) {
      const int p = poses.parents[j];
      if (p == subject.head || (p >= 0 && in_head[p])) in_head[j] = 1;
    }
  }
  for (int j = 0; j < joints; ++j) {
    if (is_bone(poses, j) && !in_head[j]) body.bones.push_back({poses.parents[j], j});
  }

  // Limb roots: where a named side meets the centre line, outside the head.
  for (int j : body.points) {
    const int p = poses.parents[j];
    const int s = body.joint_subject[j];
    if (p < 0 || s < 0 || in_head[j] || body.joint_side[p] != BodySide::kCentre) continue;
    if (body.joint_side[j] == BodySide::kLeft) body.subjects[s].left_roots.push_back(j);
    if (body.joint_side[j] == BodySide::kRight) body.subjects[s].right_roots.push_back(j);
  }
  return body;
}

Eigen::Vector3d head_centre(const Poses& poses, const BodyModel& body, int subject, int f) {
  const SubjectBody& s = body.subjects[subject];
  const Eigen::Vector3d head = poses.at(f, s.head);
  if (s.head_base < 0) return head;
  const Eigen::Vector3d along = head - poses.at(f, s.head_base);
  const double length = along.norm();
  if (length <= 0) return head;
  return head + along * (body.head_radius / length);
}

Eigen::Vector3d facing_direction(const Poses& poses, const BodyModel& body, int subject, int f) {
  const SubjectBody& s = body.subjects[subject];
  if (s.left_roots.empty() || s.right_roots.empty()) return Eigen::Vector3d::Zero();
  const auto centroid = [&](const std::vector<int>& joints) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (int j : joints) sum += poses.at(f, j);
    return Eigen::Vector3d(sum / static_cast<double>(joints.size()));
  };
  Eigen::Vector3d across = centroid(s.right_roots) - centroid(s.left_roots);
  across.y() = 0;
  if (across.norm() < kMinShoulderSpanFraction * poses.body_height) return Eigen::Vector3d::Zero();
  // Facing +z with up +y, a body's right is at -x: forward = up × right.
  return Eigen::Vector3d::UnitY().cross(across).normalized();
}

}  // namespace dyncomic
