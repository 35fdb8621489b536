#include "dyncomic/tree/combining_complexity.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "dyncomic/snapshot/body_model.h"

#include "snapshot/test_poses.h"
#include "support/shared_data.h"

namespace dyncomic {
namespace {

Eigen::Vector3d at_angle(double degrees) {
  const double a = degrees * std::numbers::pi / 180;
  return {std::sin(a), 0.0, std::cos(a)};
}

TEST(CombiningComplexity, PlaneTermIsTheAngleOverNinetyDegreesCappedAtOne) {
  const Eigen::Vector3d n = at_angle(0);
  EXPECT_NEAR(plane_term(n, at_angle(0)), 0.0, 1e-7);
  EXPECT_NEAR(plane_term(n, at_angle(45)), 0.5, 1e-12);
  EXPECT_NEAR(plane_term(n, at_angle(90)), 1.0, 1e-12);
  EXPECT_NEAR(plane_term(n, at_angle(135)), 1.0, 1e-12);
  EXPECT_NEAR(plane_term(n, at_angle(180)), 1.0, 1e-12);
  EXPECT_NEAR(plane_term(n, Eigen::Vector3d(0, 1, 1).normalized()), 0.5, 1e-12);
}

TEST(CombiningComplexity, LengthTermIsInSecondsWhateverTheFrameRate) {
  // One second of difference: 1 − e^(−σ2) with σ2 = 1 per second.
  EXPECT_NEAR(length_term({0, 59}, {60, 179}, 1.0 / 60), 1 - std::exp(-1.0), 1e-12);
  EXPECT_NEAR(length_term({0, 119}, {120, 359}, 1.0 / 120), 1 - std::exp(-1.0), 1e-12);
  EXPECT_EQ(length_term({0, 29}, {30, 59}, 1.0 / 30), 0.0);
}

TEST(CombiningComplexity, PoseTermFollowsEquationSeven) {
  EXPECT_EQ(pose_term(0), 0.0);
  EXPECT_NEAR(pose_term(100), 1 - std::exp(-3.0), 1e-12);  // σ1 = 0.03
  EXPECT_LT(pose_term(10), pose_term(20));
}

TEST(CombiningComplexity, WeightsOfEquationNine) {
  Poses poses = testing::blank_poses(testing::figure_names(), testing::figure_parents(), 90);
  for (int f = 0; f < 90; ++f)
    testing::set_figure(poses, f, Eigen::Vector3d(0, 0.95, 0.01 * f), f < 30 ? 0.3 : 1.1, 0.01 * f);
  const BodyModel body = make_body_model(poses);
  const PoseClouds clouds = make_pose_clouds(poses, body);
  const CombiningComplexity c =
      combining_complexity(at_angle(0), {0, 29}, at_angle(30), {30, 89}, clouds, poses.frame_time);
  EXPECT_NEAR(c.plane, 1.0 / 3, 1e-12);
  EXPECT_NEAR(c.length, 1 - std::exp(-0.5), 1e-12);
  EXPECT_NEAR(c.pose, pose_term(c.raw_pose), 1e-15);
  EXPECT_GT(c.raw_pose, 0.0);
  EXPECT_NEAR(c.total, 0.5 * c.plane + 1.0 * c.pose + 0.01 * c.length, 1e-15);
}

// A slow but obviously correct Eq. 4.
double brute_force_pose_complexity(const Poses& poses, const BodyModel& body, FrameRange a,
                                   FrameRange b) {
  auto one_way = [&](FrameRange from, FrameRange to) {
    double sum = 0;
    for (int f = from.first; f <= from.last; ++f) {
      double nearest = 1e300;
      for (int g = to.first; g <= to.last; ++g)
        nearest = std::min(nearest, pose_distance(poses, body, f, g));
      sum += nearest;
    }
    return sum / from.size();
  };
  return one_way(a, b) + one_way(b, a);
}

TEST(PoseComplexity, ExactIsEquationFourAndSampledIsExactOnShortDurations) {
  DYNCOMIC_REQUIRE_SHARED_DATA();
  const Poses poses = testing::load_poses(::dyncomic::testing::shared_data_dir() /
                                          "bandai-1/data/dataset-1_kick_normal_001.bvh");
  const BodyModel body = make_body_model(poses);
  const PoseClouds clouds = make_pose_clouds(poses, body);
  for (auto [a, b] : {std::pair<FrameRange, FrameRange>{{0, 33}, {34, 101}},
                      {{100, 160}, {161, 200}},
                      {{10, 10}, {11, 90}}}) {
    SCOPED_TRACE(a.first);
    const double expected = brute_force_pose_complexity(poses, body, a, b);
    EXPECT_NEAR(pose_complexity(clouds, a, b, PoseComplexityMethod::kExact), expected,
                1e-9 * expected);
    EXPECT_NEAR(pose_complexity(clouds, a, b, PoseComplexityMethod::kSampled), expected,
                1e-9 * expected);
  }
  // A duration against itself: every frame finds itself.
  EXPECT_NEAR(pose_complexity(clouds, {0, 99}, {0, 99}, PoseComplexityMethod::kExact), 0.0, 1e-4);
}

TEST(PoseComplexity, SampledStaysWithinTwoPercentOnLongDurations) {
  DYNCOMIC_REQUIRE_SHARED_DATA();
  // Durations of several hundred frames at 120 fps (well over kPoseQueryFrames).
  const Poses poses =
      testing::load_poses(::dyncomic::testing::shared_data_dir() / "cmu-131/131_03.bvh");
  const BodyModel body = make_body_model(poses);
  const PoseClouds clouds = make_pose_clouds(poses, body);
  for (auto [a, b] : {std::pair<FrameRange, FrameRange>{{0, 499}, {500, 1101}},
                      {{200, 459}, {460, 899}},
                      {{0, 150}, {151, 1000}}}) {
    SCOPED_TRACE(a.first);
    const double exact = pose_complexity(clouds, a, b, PoseComplexityMethod::kExact);
    const double sampled = pose_complexity(clouds, a, b, PoseComplexityMethod::kSampled);
    EXPECT_NEAR(sampled, exact, 0.02 * exact);
  }
}

}  // namespace
}  // namespace dyncomic
