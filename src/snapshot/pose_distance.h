// The pose distance of Kovar, Gleicher and Pighin 2002 ("Motion Graphs"),
// used for key-pose choice (§4.2) and the pose complexity of Eq. 4 (§5.2).
//
// Two poses are compared as weighted point clouds of the body points
// (BodyModel): the second is first moved by the rigid motion that best aligns
// it with the first among rotations about the vertical axis and translations
// on the floor (KGP02's closed form), since where a body stands and which way
// it faces says nothing about its pose. The distance is the weighted RMS of
// the remaining point offsets, in *pose distance units* of 1/400 of the body
// height (so 1 unit is about 4 mm on a 1.7 m person, whatever the file's
// unit). KGP02 compare windows of frames; we compare single frames (a window
// of one): the trajectories of a snapshot already show the motion around a
// pose, and Eq. 4 compares every frame anyway.
#pragma once

#include <span>
#include <vector>

#include "dyncomic/motion/poses.h"
#include "dyncomic/snapshot/body_model.h"

namespace dyncomic {

// Pose distance units per body height (see above): the scale at which
// σ1 = 0.03 of Eq. 7 spreads C'pose over [0, 1] on real data. Calibrated on
// the 1,523 merges of the 174 bandai-1 trees (docs/method.md, "Calibration"):
// their median C_pose is 5.6% of the body height, which at 400 units per body
// height is 22.5 units and C'pose = 1 − exp(−0.03 · 22.5) = 0.49, the middle
// of [0, 1]; the 10% and 90% quantiles then fall at about 0.3 and 0.8.
inline constexpr double kPoseDistanceUnitsPerBodyHeight = 400.0;

// Body-point clouds of some frames, prepared so that the aligned distance of
// two of them costs three dot products (KGP02's closed form).
//
// For frame i (0-based in `frames` order) and body point k with weight w_k,
// coordinates are scaled by sqrt(w_k) and divided by the body height, and the
// horizontal ones are taken relative to the weighted horizontal centroid:
//   x(i) = [ x_k ], z(i) = [ z_k ], y(i) = [ y_k ]   (P values each),
//   stored as one row of 3P values [x | z | y], plus
//   norm(i) = Σ_k (x_k² + z_k² + y_k²).
struct PoseClouds {
  int point_count = 0;         // P
  std::vector<int> frames;     // the frame each row is taken from
  std::vector<double> coords;  // rows × 3P
  std::vector<double> norms;   // rows

  int size() const { return static_cast<int>(frames.size()); }
  const double* row(int i) const {
    return coords.data() + static_cast<std::size_t>(i) * 3 * static_cast<std::size_t>(point_count);
  }
};

// Clouds of the given frames (each a valid frame of `poses`, any order).
// Throws RequestError for poses that are not normalised (require_normalized).
PoseClouds make_pose_clouds(const Poses& poses, const BodyModel& body, std::span<const int> frames);
// Clouds of every frame, row f = frame f.
PoseClouds make_pose_clouds(const Poses& poses, const BodyModel& body);

// Squared aligned distance between rows i of `a` and j of `b`, in squared
// body heights (weights sum to 1, so this is the weighted mean squared
// offset): min over θ, x0, z0 of Σ w_k |p_k − T(θ, x0, z0) q_k|². With the
// horizontal centroids aligned, the best rotation gives
//   D² = norm(a_i) + norm(b_j) − 2 (√(A² + B²) + C),
//   A = Σ x x' + z z',  B = Σ x z' − z x',  C = Σ y y'.
double aligned_squared_distance(const PoseClouds& a, int i, const PoseClouds& b, int j);

// Pose distance units (see above) from an aligned squared distance.
double pose_distance_from_squared(double squared);

// The pose distance between frames f and g of `poses`, in pose distance units.
double pose_distance(const Poses& poses, const BodyModel& body, int f, int g);

}  // namespace dyncomic
