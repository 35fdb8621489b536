#include "dyncomic/snapshot/pose_distance.h"

#include <cmath>
#include <numbers>
#include <random>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "dyncomic/snapshot/body_model.h"

#include "snapshot/test_poses.h"
#include "support/shared_data.h"

namespace dyncomic {
namespace {

using testing::blank_poses;
using testing::figure_names;
using testing::figure_parents;
using testing::position;
using testing::set_figure;

// Frame 1 = frame 0 moved by `transform` (applied to every joint).
Poses pose_and_copy(const Eigen::Affine3d& transform, double arm_spread = 0.7,
                    double knee_lift = 0.4) {
  Poses poses = blank_poses(figure_names(), figure_parents(), 2);
  set_figure(poses, 0, Eigen::Vector3d(0.3, 0.95, -0.2), arm_spread, knee_lift);
  for (int j = 0; j < poses.joint_count(); ++j) position(poses, 1, j) = transform * poses.at(0, j);
  return poses;
}

Eigen::Affine3d about_vertical(double angle, const Eigen::Vector3d& floor_shift) {
  return Eigen::Translation3d(floor_shift) * Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitY());
}

TEST(PoseDistance, ZeroForACopyTurnedAboutTheVerticalAndMovedOnTheFloor) {
  for (double degrees : {0.0, 30.0, 90.0, 179.0, -120.0}) {
    SCOPED_TRACE(degrees);
    const Poses poses = pose_and_copy(
        about_vertical(degrees * std::numbers::pi / 180, Eigen::Vector3d(2.5, 0, -7.0)));
    const BodyModel body = make_body_model(poses);
    EXPECT_NEAR(pose_distance(poses, body, 0, 1), 0.0, 1e-5);
    EXPECT_NEAR(pose_distance(poses, body, 0, 0), 0.0, 1e-5);
  }
}

TEST(PoseDistance, PositiveOtherwise) {
  struct Case {
    const char* what;
    Eigen::Affine3d transform;
  };
  const std::vector<Case> cases{
      {"lifted off the floor", Eigen::Affine3d(Eigen::Translation3d(0, 0.1, 0))},
      {"tilted about x", Eigen::Affine3d(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()))},
      {"tilted about z", Eigen::Affine3d(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()))},
      {"mirrored", Eigen::Affine3d(Eigen::Scaling(-1.0, 1.0, 1.0))},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    const Poses poses = pose_and_copy(c.transform);
    EXPECT_GT(pose_distance(poses, make_body_model(poses), 0, 1), 1.0);
  }
  // A different pose, however placed.
  Poses poses = blank_poses(figure_names(), figure_parents(), 2);
  set_figure(poses, 0, Eigen::Vector3d(0, 0.95, 0), 0.7, 0.4);
  set_figure(poses, 1, Eigen::Vector3d(3, 0.95, 1), 1.2, 0.4);
  EXPECT_GT(pose_distance(poses, make_body_model(poses), 0, 1), 1.0);
}

TEST(PoseDistance, IsTheBestAlignmentAmongAllTurns) {
  // Against brute force: the aligned distance equals the least weighted RMS
  // offset over turns of the second pose about its centroid's vertical, on
  // a 0.05° grid, with centroids matched (random poses, fixed seed).
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(0.0, 1.5), turn(-3.0, 3.0);
  for (int trial = 0; trial < 20; ++trial) {
    Poses poses = blank_poses(figure_names(), figure_parents(), 2);
    set_figure(poses, 0, Eigen::Vector3d(0, 0.95, 0), angle(rng), angle(rng));
    set_figure(poses, 1, Eigen::Vector3d(0, 0.95, 0), angle(rng), angle(rng));
    const Eigen::Affine3d spin = about_vertical(turn(rng), Eigen::Vector3d(1, 0, 2));
    for (int j = 0; j < poses.joint_count(); ++j) position(poses, 1, j) = spin * poses.at(1, j);
    const BodyModel body = make_body_model(poses);
    auto centroid = [&](int f) {
      Eigen::Vector3d c = Eigen::Vector3d::Zero();
      for (int k = 0; k < body.point_count(); ++k)
        c += body.weights[k] * poses.at(f, body.points[k]);
      c.y() = 0;
      return c;
    };
    const Eigen::Vector3d c0 = centroid(0), c1 = centroid(1);
    double best = 1e9;
    for (int step = 0; step < 7200; ++step) {
      const Eigen::AngleAxisd r(step * 2 * std::numbers::pi / 7200, Eigen::Vector3d::UnitY());
      double sum = 0;
      for (int k = 0; k < body.point_count(); ++k) {
        const int j = body.points[k];
        sum += body.weights[k] * ((poses.at(0, j) - c0) - r * (poses.at(1, j) - c1)).squaredNorm();
      }
      best = std::min(best, sum);
    }
    const double expected = kPoseDistanceUnitsPerBodyHeight * std::sqrt(best) / poses.body_height;
    EXPECT_NEAR(pose_distance(poses, body, 0, 1), expected, 1e-3 * expected + 1e-6);
  }
}

TEST(PoseDistance, IsSymmetricAndInBodyRelativeUnits) {
  Poses poses = blank_poses(figure_names(), figure_parents(), 2);
  set_figure(poses, 0, Eigen::Vector3d(0, 0.95, 0), 0.3, 0.0);
  set_figure(poses, 1, Eigen::Vector3d(1, 0.95, 0), 1.3, 0.9);
  const BodyModel body = make_body_model(poses);
  const double d = pose_distance(poses, body, 0, 1);
  EXPECT_NEAR(pose_distance(poses, body, 1, 0), d, 1e-9);
  // The same figure in centimetres: the same distance.
  Poses centimetres = poses;
  for (auto& p : centimetres.positions) p *= 100;
  centimetres.body_height *= 100;
  EXPECT_NEAR(pose_distance(centimetres, make_body_model(centimetres), 0, 1), d, 1e-9);
}

TEST(PoseDistance, LeavesHelperJointsOut) {
  DYNCOMIC_REQUIRE_SHARED_DATA();
  // bandai-1's joint_Root stays at the origin while the body walks away: it
  // is no body point, so it neither counts in distances nor gets a weight.
  const auto path =
      ::dyncomic::testing::shared_data_dir() / "bandai-1/data/dataset-1_walk_normal_001.bvh";
  const Poses poses = testing::load_poses(path);
  ASSERT_EQ(poses.joint_names[0], "joint_Root");
  const BodyModel body = make_body_model(poses);
  EXPECT_EQ(std::count(body.points.begin(), body.points.end(), 0), 0);
  double total = 0;
  for (double w : body.weights) total += w;
  EXPECT_NEAR(total, 1.0, 1e-12);
  // The walker's first and a later frame of the same gait phase are close
  // although it has walked metres away from joint_Root.
  const double same_phase = pose_distance(poses, body, 42, 75);
  const double other_phase = pose_distance(poses, body, 42, 58);
  EXPECT_LT(same_phase, 0.25 * other_phase);  // about 5 against 52 units
}

}  // namespace
}  // namespace dyncomic
