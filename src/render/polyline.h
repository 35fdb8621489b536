// Polylines on the page: simplification keeps long trajectories small in the file.
#pragma once

#include <span>
#include <vector>

#include <Eigen/Core>

namespace dyncomic {

// Douglas–Peucker: the subsequence of `points` (page points, the first and
// last always kept) that stays within `tolerance` of the original.
// Deterministic; iterative, so 100k-point paths do not recurse deeply.
std::vector<Eigen::Vector2d> simplify_polyline(std::span<const Eigen::Vector2d> points,
                                               double tolerance);

// Total length of the polyline.
double polyline_length(std::span<const Eigen::Vector2d> points);

}  // namespace dyncomic
