#include "dyncomic/snapshot/pose_distance.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numeric>

#include "dyncomic/motion/normalize.h"

namespace dyncomic {

PoseClouds make_pose_clouds(const Poses& poses, const BodyModel& body,
                            std::span<const int> frames) {
  require_normalized(poses);
  PoseClouds clouds;
  const int points = body.point_count();
  clouds.point_count = points;
  clouds.frames.assign(frames.begin(), frames.end());
  clouds.coords.resize(frames.size() * 3 * static_cast<std::size_t>(points));
  clouds.norms.resize(frames.size());

  std::vector<double> scale(static_cast<std::size_t>(points));
  for (int k = 0; k < points; ++k) scale[k] = std::sqrt(body.weights[k]) / poses.body_height;

  for (std::size_t i = 0; i < frames.size(); ++i) {
    const int f = frames[i];
    // Weighted horizontal centroid (weights sum to 1).
    double cx = 0, cz = 0;
    for (int k = 0; k < points; ++k) {
      const Eigen::Vector3d& p = poses.at(f, body.points[k]);
      cx += body.weights[k] * p.x();
      cz += body.weights[k] * p.z();
    }
    double* row = clouds.coords.data() + i * 3 * static_cast<std::size_t>(points);
    double norm = 0;
    for (int k = 0; k < points; ++k) {
      const Eigen::Vector3d& p = poses.at(f, body.points[k]);
      const double x = (p.x() - cx) * scale[k];
      const double z = (p.z() - cz) * scale[k];
      const double y = p.y() * scale[k];
      row[k] = x;
      row[points + k] = z;
      row[2 * points + k] = y;
      norm += x * x + z * z + y * y;
    }
    clouds.norms[i] = norm;
  }
  return clouds;
}

PoseClouds make_pose_clouds(const Poses& poses, const BodyModel& body) {
  std::vector<int> all(static_cast<std::size_t>(poses.frame_count));
  std::iota(all.begin(), all.end(), 0);
  return make_pose_clouds(poses, body, all);
}

double aligned_squared_distance(const PoseClouds& a, int i, const PoseClouds& b, int j) {
  assert(a.point_count == b.point_count);
  const int points = a.point_count;
  const double* p = a.row(i);
  const double* q = b.row(j);
  double along = 0, across = 0, vertical = 0;  // A, B, C of the header
  for (int k = 0; k < points; ++k) {
    const double px = p[k], pz = p[points + k];
    const double qx = q[k], qz = q[points + k];
    along += px * qx + pz * qz;
    across += px * qz - pz * qx;
    vertical += p[2 * points + k] * q[2 * points + k];
  }
  const double squared = a.norms[i] + b.norms[j] - 2.0 * (std::hypot(along, across) + vertical);
  return std::max(squared, 0.0);
}

double pose_distance_from_squared(double squared) {
  return kPoseDistanceUnitsPerBodyHeight * std::sqrt(std::max(squared, 0.0));
}

double pose_distance(const Poses& poses, const BodyModel& body, int f, int g) {
  const int frames[2] = {f, g};
  const PoseClouds clouds = make_pose_clouds(poses, body, frames);
  return pose_distance_from_squared(aligned_squared_distance(clouds, 0, clouds, 1));
}

}  // namespace dyncomic
