#include "dyncomic/render/polyline.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

namespace dyncomic {
namespace {

using Eigen::Vector2d;

double distance_to_polyline(const Vector2d& p, const std::vector<Vector2d>& line) {
  double best = 1e300;
  for (std::size_t i = 1; i < line.size(); ++i) {
    const Vector2d ab = line[i] - line[i - 1];
    const double t =
        std::clamp((p - line[i - 1]).dot(ab) / std::max(ab.squaredNorm(), 1e-300), 0.0, 1.0);
    best = std::min(best, (p - (line[i - 1] + t * ab)).norm());
  }
  return best;
}

TEST(SimplifyPolyline, StraightLineKeepsEnds) {
  std::vector<Vector2d> points;
  for (int i = 0; i <= 100; ++i) points.emplace_back(i, 2 * i);
  const auto simple = simplify_polyline(points, 0.01);
  ASSERT_EQ(simple.size(), 2u);
  EXPECT_EQ(simple.front(), points.front());
  EXPECT_EQ(simple.back(), points.back());
}

// Every original point stays within the tolerance of the result (fixed seed).
TEST(SimplifyPolyline, WithinTolerance) {
  std::mt19937 random(7);
  std::normal_distribution<double> noise(0, 0.3);
  std::vector<Vector2d> points;
  for (int i = 0; i < 20000; ++i)
    points.emplace_back(i * 0.01, std::sin(i * 0.003) * 20 + noise(random));
  const auto simple = simplify_polyline(points, 0.1);
  EXPECT_LT(simple.size(), points.size());
  for (const Vector2d& p : points) ASSERT_LE(distance_to_polyline(p, simple), 0.1 + 1e-12);
}

TEST(PolylineLength, Sums) {
  const std::vector<Vector2d> line{{0, 0}, {3, 4}, {3, 10}};
  EXPECT_DOUBLE_EQ(polyline_length(line), 11);
}

}  // namespace
}  // namespace dyncomic
