#include "dyncomic/snapshot/key_pose_selection.h"

#include <algorithm>

#include <gtest/gtest.h>

#include "dyncomic/snapshot/body_model.h"

#include "snapshot/test_poses.h"

namespace dyncomic {
namespace {

using testing::blank_poses;
using testing::figure_names;
using testing::figure_parents;
using testing::set_figure;

// Blocks of 10 frames; the arm spread (and knee lift) of each block given.
// For scale: arm spreads 0.2 and 1.2 are 12% of the body height apart (the
// threshold kKeyPoseMinDistanceFraction is 8%), 0.2 and 2.6 are 23% apart,
// 1.2 and 2.6 16% (pose_distance in the figure's terms).
Poses blocks(const std::vector<double>& spreads, const std::vector<double>& knees = {}) {
  Poses poses =
      blank_poses(figure_names(), figure_parents(), 10 * static_cast<int>(spreads.size()));
  for (int f = 0; f < poses.frame_count; ++f)
    set_figure(poses, f, Eigen::Vector3d(0.05 * f, 0.95, 0), spreads[f / 10],
               knees.empty() ? 0.0 : knees[f / 10]);
  return poses;
}

TEST(KeyPoseSelection, AtLeastOneFromThePoolInsideTheRange) {
  const Poses poses = blocks({0.2, 0.2, 0.2, 0.2, 0.2, 0.2, 0.2, 0.2, 0.2, 0.2});
  const PoseClouds clouds = make_pose_clouds(poses, make_body_model(poses));
  const std::vector<int> pool{0, 9, 19, 29, 39, 49, 59, 69, 79, 89, 99};
  // Identical poses: one is enough, the range's last pool frame.
  EXPECT_EQ(select_key_frames(clouds, {0, 99}, pool), (std::vector<int>{99}));
  EXPECT_EQ(select_key_frames(clouds, {20, 55}, pool), (std::vector<int>{49}));
  EXPECT_EQ(select_key_frames(clouds, {10, 19}, pool), (std::vector<int>{19}));
  // No pool frame inside: the range's last frame stands in.
  EXPECT_EQ(select_key_frames(clouds, {40, 45}, pool), (std::vector<int>{45}));
}

TEST(KeyPoseSelection, AddsThePosesThatDifferMostUpToTheLimit) {
  // Spreads: blocks 0–3 alike (0.2), block 4 very different (2.6), block 7
  // different from both (1.2), the rest alike again.
  const Poses poses = blocks({0.2, 0.2, 0.2, 0.2, 2.6, 0.2, 0.2, 1.2, 0.2, 0.2});
  const PoseClouds clouds = make_pose_clouds(poses, make_body_model(poses));
  const std::vector<int> pool{0, 9, 19, 29, 39, 49, 59, 69, 79, 89, 99};
  // Last pool frame 99 first; then 49 (spread 2.6, farthest), then 79 (1.2).
  EXPECT_EQ(select_key_frames(clouds, {0, 99}, pool), (std::vector<int>{49, 79, 99}));
  // Within [0, 60]: 59 then 49.
  EXPECT_EQ(select_key_frames(clouds, {0, 60}, pool), (std::vector<int>{49, 59}));
}

TEST(KeyPoseSelection, NeverMoreThanTheLimit) {
  std::vector<double> spreads, knees;
  for (int k = 0; k < 10; ++k) {  // arms and a knee all over the place: all clearly different
    spreads.push_back(0.33 * k);
    knees.push_back(0.15 * ((k * 7) % 10));
  }
  const Poses poses = blocks(spreads, knees);
  const PoseClouds clouds = make_pose_clouds(poses, make_body_model(poses));
  std::vector<int> pool{0};
  for (int k = 0; k < 10; ++k) pool.push_back(10 * k + 9);
  const std::vector<int> keys = select_key_frames(clouds, {0, 99}, pool);
  EXPECT_EQ(static_cast<int>(keys.size()), kMaxKeyPoses);
  EXPECT_TRUE(std::is_sorted(keys.begin(), keys.end()));
  EXPECT_TRUE(std::count(keys.begin(), keys.end(), 99));
  for (int k : keys) EXPECT_TRUE(std::binary_search(pool.begin(), pool.end(), k));
}

}  // namespace
}  // namespace dyncomic
