#include "dyncomic/snapshot/trajectory_selection.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include <gtest/gtest.h>

#include "dyncomic/snapshot/body_model.h"

#include "snapshot/test_poses.h"
#include "support/shared_data.h"

namespace dyncomic {
namespace {

using testing::blank_poses;
using testing::position;

// Twelve joints, all translating along +x together (Eq. 1 centres each
// trajectory, so the common travel does not matter): joints 0–6 also circle
// in the x–y plane, joints 7–11 bob up and down; each with a small
// individual offset and amplitude, listed interleaved.
struct TwoGroups {
  Poses poses;
  std::vector<int> circling, bobbing;  // joint indices
};

TwoGroups two_groups() {
  TwoGroups g;
  const std::vector<int> circling{0, 2, 4, 6, 8, 9, 11}, bobbing{1, 3, 5, 7, 10};
  g.circling = circling;
  g.bobbing = bobbing;
  std::vector<std::string> names;
  for (int j = 0; j < 12; ++j) names.push_back("j" + std::to_string(j));
  g.poses = blank_poses(names, std::vector<int>(12, -1), 120);
  for (int f = 0; f < 120; ++f) {
    const double t = f / 120.0 * 2 * std::numbers::pi;
    for (int j : circling)
      position(g.poses, f, j) = Eigen::Vector3d(0.01 * f + 0.3 * j + (0.4 + 0.01 * j) * std::cos(t),
                                                1.0 + (0.4 + 0.01 * j) * std::sin(t), 0.05 * j);
    for (int j : bobbing)
      position(g.poses, f, j) = Eigen::Vector3d(
          0.01 * f + 0.3 * j, 1.0 + (0.05 + 0.005 * j) * std::sin(3 * t), -0.05 * j);
  }
  return g;
}

// k-means over all 12 joints of the two groups, equally weighted, every frame.
TrajectoryClusters cluster_all(const TwoGroups& g) {
  std::vector<int> candidates(12);
  std::iota(candidates.begin(), candidates.end(), 0);
  const std::vector<double> weights(12, 1.0 / 12);
  std::vector<int> frames(120);
  std::iota(frames.begin(), frames.end(), 0);
  return cluster_trajectories(g.poses, candidates, weights, frames);
}

TEST(TrajectorySelection, KMeansFindsTwoClearlySeparatedGroups) {
  const TwoGroups g = two_groups();
  const TrajectoryClusters clusters = cluster_all(g);
  std::array<std::vector<int>, 2> found = clusters.members;
  for (auto& m : found) std::sort(m.begin(), m.end());
  if (found[0] != g.circling) std::swap(found[0], found[1]);
  EXPECT_EQ(found[0], g.circling);
  EXPECT_EQ(found[1], g.bobbing);
  // One representative from each group.
  const int a = clusters.representatives[0], b = clusters.representatives[1];
  const bool a_circles = std::count(g.circling.begin(), g.circling.end(), a) == 1;
  const bool b_circles = std::count(g.circling.begin(), g.circling.end(), b) == 1;
  EXPECT_NE(a_circles, b_circles);
}

TEST(TrajectorySelection, RepresentativeIsTheMemberNearestItsClusterMean) {
  // The circling joints j move on circles of radius 0.40 + 0.01 j (their
  // constant offsets vanish in Eq. 1's centring): the group's mean circle has
  // the mean radius 0.457, nearest to joint 6's 0.46.
  const TwoGroups g = two_groups();
  const TrajectoryClusters clusters = cluster_all(g);
  const int c =
      std::count(g.circling.begin(), g.circling.end(), clusters.representatives[0]) ? 0 : 1;
  EXPECT_EQ(clusters.representatives[c], 6);
}

TEST(TrajectorySelection, IsDeterministicAndIndependentOfCandidateOrderForTheGroups) {
  const TwoGroups g = two_groups();
  std::vector<int> forward(12), backward(12);
  std::iota(forward.begin(), forward.end(), 0);
  std::iota(backward.rbegin(), backward.rend(), 0);
  const std::vector<double> weights(12, 1.0 / 12);
  std::vector<int> frames(120);
  std::iota(frames.begin(), frames.end(), 0);
  auto groups = [&](const std::vector<int>& candidates) {
    const TrajectoryClusters c = cluster_trajectories(g.poses, candidates, weights, frames);
    std::array<std::vector<int>, 2> joints;
    for (int k = 0; k < 2; ++k) {
      for (int i : c.members[k]) joints[k].push_back(candidates[i]);
      std::sort(joints[k].begin(), joints[k].end());
    }
    std::sort(joints.begin(), joints.end());
    return joints;
  };
  EXPECT_EQ(groups(forward), groups(forward));
  EXPECT_EQ(groups(forward), groups(backward));
}

TEST(TrajectorySelection, ARigidlyTranslatingBodyStillGetsTwoTrajectories) {
  std::vector<std::string> names{"a", "b", "c"};
  Poses poses = blank_poses(names, {-1, 0, 1}, 30);
  for (int f = 0; f < 30; ++f)
    for (int j = 0; j < 3; ++j) position(poses, f, j) = Eigen::Vector3d(0.1 * f, 1.0 + 0.2 * j, 0);
  const TrajectoryClusters c =
      cluster_trajectories(poses, std::vector<int>{0, 1, 2}, std::vector<double>{1, 1, 1},
                           std::vector<int>{0, 5, 10, 29});
  EXPECT_FALSE(c.members[0].empty());
  EXPECT_FALSE(c.members[1].empty());
  EXPECT_EQ(c.members[0].size() + c.members[1].size(), 3u);
}

// The test figure (test_poses.h) waving: joints 3/4 the left elbow and hand,
// 5/6 the right ones, 7/8 the left knee and foot.
Poses waving_figure(bool both_arms, double knee_swing) {
  Poses poses = blank_poses(testing::figure_names(), testing::figure_parents(), 120);
  for (int f = 0; f < 120; ++f) {
    const double t = f / 120.0 * 2 * std::numbers::pi;
    testing::set_figure(poses, f, {0, 0.95, 0}, 1.2 + 0.8 * std::sin(3 * t),
                        knee_swing * std::sin(t));
    if (!both_arms) {  // the right arm hangs still
      const Eigen::Vector3d shoulder(0, 1.45, 0), down(-std::sin(0.2), -std::cos(0.2), 0);
      position(poses, f, 5) = shoulder + 0.3 * down;
      position(poses, f, 6) = shoulder + 0.6 * down;
    }
  }
  return poses;
}

TEST(TrajectorySelection, BothWavingHandsAreShownNotAStillLeg) {
  // Everything but the arms stands still: k-means with the members nearest
  // the clusters' means would put the still body in one cluster and draw a
  // dot on it. The moving points (the arms) span two body parts, so the two
  // groups are found among them: one trajectory on each arm.
  const Poses poses = waving_figure(true, 0.0);
  const std::array<int, 2> joints =
      select_trajectory_joints(poses, make_body_model(poses), {0, poses.frame_count - 1});
  EXPECT_TRUE(joints[0] == 3 || joints[0] == 4) << joints[0];
  EXPECT_TRUE(joints[1] == 5 || joints[1] == 6) << joints[1];
}

TEST(TrajectorySelection, OneWavingArmAndTheOtherPartThatMovesMost) {
  // One arm waves, the left leg swings a little: the arm's motion, and of
  // the rest of the body the point that moves most (the left knee, which
  // the test figure's straight shank moves with its foot; the first of equals).
  const Poses poses = waving_figure(false, 0.1);
  const std::array<int, 2> joints =
      select_trajectory_joints(poses, make_body_model(poses), {0, poses.frame_count - 1});
  EXPECT_TRUE(joints[0] == 3 || joints[0] == 4) << joints[0];
  EXPECT_EQ(joints[1], 7);
}

TEST(TrajectorySelection, RealMotionsGetTwoDistinctBodyPoints) {
  DYNCOMIC_REQUIRE_SHARED_DATA();
  for (const char* name :
       {"cmu-131/131_02.bvh", "cmu-cc/005_02.bvh", "bandai-1/data/dataset-1_walk_normal_001.bvh"}) {
    SCOPED_TRACE(name);
    const Poses poses = testing::load_poses(::dyncomic::testing::shared_data_dir() / name);
    const BodyModel body = make_body_model(poses);
    const std::array<int, 2> joints =
        select_trajectory_joints(poses, body, {0, poses.frame_count - 1});
    EXPECT_LT(joints[0], joints[1]);
    for (int j : joints) EXPECT_EQ(std::count(body.points.begin(), body.points.end(), j), 1);
  }
}

}  // namespace
}  // namespace dyncomic
