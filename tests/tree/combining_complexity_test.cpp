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

TEST(CombiningComplexity, LengthTermCountsDoublingsOfTheMergedDurationInSeconds) {
  // log2(1 + (‖a‖ + ‖b‖) / τ), τ = 5 s: 1 at τ, one more for every doubling
  // beyond, whatever the frame rate.
  EXPECT_NEAR(length_term({0, 119}, {120, 299}, 1.0 / 60), 1.0, 1e-12);   // 2 s + 3 s
  EXPECT_NEAR(length_term({0, 239}, {240, 599}, 1.0 / 120), 1.0, 1e-12);  // the same at 120 fps
  EXPECT_NEAR(length_term({0, 299}, {300, 1199}, 1.0 / 80), 2.0, 1e-12);  // 15 s
  EXPECT_NEAR(length_term({0, 0}, {1, 1}, 1.0 / 30), std::log2(1 + 2.0 / 30 / 5), 1e-12);
  // Only the sum counts (the shorter pair combines first, §5.2), and it has no
  // ceiling: ten minutes and an hour are told apart as well as 5 s and 10 s.
  EXPECT_EQ(length_term({0, 9}, {10, 99}, 0.01), length_term({0, 49}, {50, 99}, 0.01));
  const double ten_minutes = length_term({0, 35999}, {36000, 71999}, 1.0 / 120);
  const double one_hour = length_term({0, 215999}, {216000, 431999}, 1.0 / 120);
  EXPECT_NEAR(one_hour - ten_minutes, std::log2((1 + 3600.0 / 5) / (1 + 600.0 / 5)), 1e-12);
  EXPECT_GT(one_hour - ten_minutes, 2.5);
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
  EXPECT_NEAR(c.length, std::log2(1 + 1.5 / 5), 1e-12);  // 90 frames at 60 fps
  EXPECT_NEAR(c.pose, pose_term(c.raw_pose), 1e-15);
  EXPECT_GT(c.raw_pose, 0.0);
  EXPECT_NEAR(c.total, 0.5 * c.plane + 1.0 * c.pose + 1.5 * c.length, 1e-15);
}

// A slow but obviously correct Eq. 4.
double brute_force_one_way(const Poses& poses, const BodyModel& body, FrameRange from,
                           FrameRange to) {
  double sum = 0;
  for (int f = from.first; f <= from.last; ++f) {
    double nearest = 1e300;
    for (int g = to.first; g <= to.last; ++g)
      nearest = std::min(nearest, pose_distance(poses, body, f, g));
    sum += nearest;
  }
  return sum / from.size();
}

double brute_force_pose_complexity(const Poses& poses, const BodyModel& body, FrameRange a,
                                   FrameRange b) {
  return brute_force_one_way(poses, body, a, b) + brute_force_one_way(poses, body, b, a);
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
    // Eq. 4's two sums one at a time.
    const double one_way = brute_force_one_way(poses, body, a, b);
    for (auto method : {PoseComplexityMethod::kExact, PoseComplexityMethod::kSampled})
      EXPECT_NEAR(directed_pose_complexity(clouds, a, b, method), one_way, 1e-9 * one_way);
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
