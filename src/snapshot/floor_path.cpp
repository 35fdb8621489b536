#include "dyncomic/snapshot/floor_path.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "dyncomic/snapshot/scene2d.h"

namespace dyncomic {
namespace {

// Below this horizontal length a view counts as straight from above.
constexpr double kVerticalEpsilon = 1e-9;

}  // namespace

FloorPath floor_path(const Poses& poses, const BodyModel& body, const Snapshot& root, int subject) {
  // Up the map: away from the whole motion's camera; for a view from
  // straight above, its screen up.
  Eigen::Vector3d away(-root.view_direction.x(), 0.0, -root.view_direction.z());
  if (away.norm() <= kVerticalEpsilon) away = {root.screen_up.x(), 0.0, root.screen_up.z()};
  if (away.norm() <= kVerticalEpsilon) away = {0.0, 0.0, -1.0};
  away.normalize();
  const Eigen::Vector3d right = away.cross(Eigen::Vector3d::UnitY());
  const double scale = kPictureUnitsPerBodyHeight / poses.body_height;
  const int step =
      std::max(1, static_cast<int>(std::lround(kFloorPathStepSeconds / poses.frame_time)));

  FloorPath path;
  const auto add = [&](int f) {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    double total = 0;
    for (int k = 0; k < body.point_count(); ++k) {
      if (subject >= 0 && body.point_subject[k] != subject) continue;
      centre += body.weights[k] * poses.at(f, body.points[k]);
      total += body.weights[k];
    }
    if (total > 0) centre /= total;
    const Eigen::Vector2d p(centre.dot(right) * scale, -centre.dot(away) * scale);
    const bool last = f == poses.frame_count - 1;
    if (!path.points.empty() && !last && (p - path.points.back()).norm() < kFloorPathMinSpacing)
      return;
    path.points.push_back(p);
    path.frames.push_back(f);
  };
  for (int f = 0; f < poses.frame_count; f += step) add(f);
  if (path.frames.empty() || path.frames.back() != poses.frame_count - 1)
    add(poses.frame_count - 1);
  return path;
}

bool path_travels(const FloorPath& path) {
  double farthest = 0;
  for (const auto& p : path.points) farthest = std::max(farthest, (p - path.points[0]).norm());
  return farthest >= kFloorMapMinTravelFraction * kPictureUnitsPerBodyHeight;
}

}  // namespace dyncomic
