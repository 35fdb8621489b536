#include "dyncomic/snapshot/view_selection.h"

#include <cmath>
#include <numbers>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

namespace dyncomic {
namespace {

constexpr double kDegree = std::numbers::pi / 180;

double elevation_degrees(const Eigen::Vector3d& n) { return std::asin(n.y()) / kDegree; }

TEST(ViewGrid, TenDegreeLatitudeLongitudeGridOverTheUpperHemisphere) {
  const std::vector<Eigen::Vector3d> grid = view_grid();
  ASSERT_EQ(grid.size(), 9u * 36u + 1u);  // latitudes 0..80 × 36 longitudes, and the pole
  for (const auto& n : grid) {
    EXPECT_NEAR(n.norm(), 1.0, 1e-12);
    EXPECT_GE(n.y(), -1e-12);
    const double latitude = elevation_degrees(n);
    EXPECT_NEAR(latitude, 10 * std::round(latitude / 10), 1e-9);
  }
  EXPECT_TRUE(grid.front().isApprox(Eigen::Vector3d::UnitZ()));
  EXPECT_TRUE(grid[9].isApprox(Eigen::Vector3d::UnitX()));  // longitude 90°
  EXPECT_TRUE(grid.back().isApprox(Eigen::Vector3d::UnitY()));
  EXPECT_NEAR(std::acos(grid[0].dot(grid[1])) / kDegree, 10.0, 1e-9);
}

TEST(ConvexHullArea, KnownShapes) {
  const std::vector<Eigen::Vector2d> square{{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5, 0.5}, {0.2, 0.9}};
  EXPECT_NEAR(convex_hull_area(square), 1.0, 1e-12);
  const std::vector<Eigen::Vector2d> triangle{{0, 0}, {4, 0}, {0, 3}, {1, 1}};
  EXPECT_NEAR(convex_hull_area(triangle), 6.0, 1e-12);
  const std::vector<Eigen::Vector2d> line{{0, 0}, {1, 1}, {2, 2}, {3, 3}};
  EXPECT_EQ(convex_hull_area(line), 0.0);
  EXPECT_EQ(convex_hull_area(std::vector<Eigen::Vector2d>{{0, 0}, {1, 0}}), 0.0);
}

TEST(ScreenUp, IsWorldUpProjectedAndStableStraightFromAbove) {
  const Eigen::Vector3d top_up(0, 0, -1);
  // From the side: world up.
  EXPECT_TRUE(screen_up_for(Eigen::Vector3d::UnitX(), top_up).isApprox(Eigen::Vector3d::UnitY()));
  // Tilted: perpendicular to the view, unit, with a positive up component.
  for (double elevation : {10.0, 45.0, 80.0, 89.9}) {
    for (double azimuth : {0.0, 70.0, 200.0}) {
      const Eigen::Vector3d n(std::cos(elevation * kDegree) * std::sin(azimuth * kDegree),
                              std::sin(elevation * kDegree),
                              std::cos(elevation * kDegree) * std::cos(azimuth * kDegree));
      const Eigen::Vector3d up = screen_up_for(n, top_up);
      EXPECT_NEAR(up.norm(), 1.0, 1e-12);
      EXPECT_NEAR(up.dot(n), 0.0, 1e-12);
      EXPECT_GT(up.y(), 0.0);
    }
  }
  // Straight from above: the motion's top-view up, which is the limit of
  // climbing to the pole from the side opposite to it (here from +z).
  const Eigen::Vector3d pole = Eigen::Vector3d::UnitY();
  EXPECT_TRUE(screen_up_for(pole, top_up).isApprox(top_up));
  const Eigen::Vector3d almost(0, std::sin(89.999 * kDegree), std::cos(89.999 * kDegree));
  EXPECT_LT((screen_up_for(almost, top_up) - top_up).norm(), 1e-4);
}

TEST(ScreenUp, TopViewKeepsTheWholeMotionsLeftAndRight) {
  // The whole motion seen from +x (travel along -z reads left to right):
  // from above, screen up is -x, so screen right (up × n) stays -z.
  const Eigen::Vector3d entire = Eigen::Vector3d::UnitX();
  const Eigen::Vector3d up =
      top_view_screen_up(entire, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  EXPECT_TRUE(up.isApprox(-Eigen::Vector3d::UnitX()));
  const Eigen::Vector3d side_right = Eigen::Vector3d::UnitY().cross(entire);
  const Eigen::Vector3d top_right = up.cross(Eigen::Vector3d::UnitY());
  EXPECT_TRUE(side_right.isApprox(top_right));
  // The whole motion seen from above: its main horizontal axis runs along the
  // screen's x, in the direction of travel.
  const Eigen::Vector3d spread(1, 0, 1), travel(-2, 0, -1);
  const Eigen::Vector3d pole_up = top_view_screen_up(Eigen::Vector3d::UnitY(), spread, travel);
  const Eigen::Vector3d right = pole_up.cross(Eigen::Vector3d::UnitY());
  EXPECT_TRUE(right.isApprox(-spread.normalized()));
}

// A path along `path` and a flat figure standing in the plane of the path
// and the vertical, as a walker's stride does (1.7 tall, 0.5 wide).
ViewContent figure_and_path(const Eigen::Vector3d& path) {
  ViewContent content;
  std::vector<Eigen::Vector3d> line;
  for (int k = 0; k <= 10; ++k) line.push_back(path * (k / 10.0) + Eigen::Vector3d(0, 1, 0));
  content.trajectories.push_back(line);
  const Eigen::Vector3d along = path.norm() > 0 ? path.normalized() : Eigen::Vector3d::UnitX();
  content.figures.push_back({-0.25 * along, 0.25 * along, Eigen::Vector3d(0, 1.7, 0),
                             Eigen::Vector3d(0, 0.9, 0) + 0.1 * along});
  content.travel = path;
  return content;
}

TEST(ChooseView, SideOnToAStraightPathAndReadingLeftToRight) {
  for (const Eigen::Vector3d& path :
       {Eigen::Vector3d(3, 0, 0), Eigen::Vector3d(0, 0, -3), Eigen::Vector3d(2, 0, 2)}) {
    SCOPED_TRACE(path.transpose());
    const ViewChoice view =
        choose_view(figure_and_path(path), 1.7, std::nullopt, Eigen::Vector3d(0, 0, -1));
    EXPECT_NEAR(view.direction.dot(path.normalized()), 0.0, std::sin(15 * kDegree));
    EXPECT_LE(elevation_degrees(view.direction), 20.0);
    // Travel runs to the right on the screen.
    EXPECT_GT(path.dot(view.screen_up.cross(view.direction)), 0.0);
  }
}

TEST(ChooseView, StaysWithinNinetyDegreesOfTheConeAxis) {
  const ViewContent content = figure_and_path(Eigen::Vector3d(3, 0, 0));
  for (const Eigen::Vector3d& axis : {Eigen::Vector3d(0, 0, -1), Eigen::Vector3d(1, 0, 0),
                                      Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0.3, 0.5, 0.8)}) {
    SCOPED_TRACE(axis.transpose());
    const Eigen::Vector3d a = axis.normalized();
    const ViewChoice view = choose_view(content, 1.7, a, Eigen::Vector3d(0, 0, -1));
    EXPECT_GE(view.direction.dot(a), -1e-9);
  }
  // The unconstrained best (side-on, from -z or +z) is kept when inside.
  const ViewChoice free = choose_view(content, 1.7, std::nullopt, Eigen::Vector3d(0, 0, -1));
  const ViewChoice within = choose_view(content, 1.7, free.direction, Eigen::Vector3d(0, 0, -1));
  EXPECT_TRUE(free.direction.isApprox(within.direction));
}

TEST(ChooseView, FromAboveForALongCircularPath) {
  // Two laps of a circle of radius 2 around a single small pose: the path,
  // 25 body heights long, dominates and is seen whole only from above.
  ViewContent content = figure_and_path(Eigen::Vector3d::Zero());
  content.trajectories.clear();
  std::vector<Eigen::Vector3d> circle;
  for (int k = 0; k <= 64; ++k)
    circle.emplace_back(2 * std::cos(k * 4 * std::numbers::pi / 64), 1.0,
                        2 * std::sin(k * 4 * std::numbers::pi / 64));
  content.trajectories.push_back(circle);
  const ViewChoice view = choose_view(content, 1.7, std::nullopt, Eigen::Vector3d(0, 0, -1));
  EXPECT_GT(elevation_degrees(view.direction), 45.0);
}

TEST(ChooseView, ScoreDoesNotDependOnTheLengthUnit) {
  ViewContent metres = figure_and_path(Eigen::Vector3d(3, 0, 1)), centimetres = metres;
  for (auto& line : centimetres.trajectories)
    for (auto& p : line) p *= 100;
  for (auto& figure : centimetres.figures)
    for (auto& p : figure) p *= 100;
  for (const auto& n : view_grid())
    EXPECT_NEAR(view_score(metres, n, 1.7), view_score(centimetres, n, 170), 1e-9);
}

}  // namespace
}  // namespace dyncomic
