#include "dyncomic/motion/forward_kinematics.h"

#include <gtest/gtest.h>

#include "dyncomic/common/error.h"
#include "dyncomic/motion/bvh_reader.h"

namespace dyncomic {
namespace {

constexpr double kTolerance = 1e-9;

// A root with 6 channels in the given rotation order, one child 10 up, and
// its end site 5 further up.
std::string two_joint_bvh(const std::string& rotation_order, const std::string& frame) {
  return "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition Zposition " +
         rotation_order +
         "\n JOINT Chest\n {\n  OFFSET 0 10 0\n  CHANNELS 0\n  End Site\n  {\n   OFFSET 0 5 0\n  "
         "}\n"
         " }\n}\nMOTION\nFrames: 1\nFrame Time: 0.1\n" +
         frame + "\n";
}

TEST(ForwardKinematics, TranslatesThenRotatesTheRoot) {
  // Rz(90°) turns the child's offset (0, 10, 0) into (-10, 0, 0).
  const Motion motion =
      read_bvh(two_joint_bvh("Zrotation Xrotation Yrotation", "1 2 3 90 0 0"), "f");
  const Poses poses = compute_world_positions(motion);
  ASSERT_EQ(poses.joint_count(), 3);
  EXPECT_TRUE(poses.at(0, 0).isApprox(Eigen::Vector3d(1, 2, 3), kTolerance));
  EXPECT_TRUE(poses.at(0, 1).isApprox(Eigen::Vector3d(-9, 2, 3), kTolerance));
  EXPECT_TRUE(poses.at(0, 2).isApprox(Eigen::Vector3d(-14, 2, 3), kTolerance));
  EXPECT_FALSE(poses.y_up);
}

TEST(ForwardKinematics, ComposesRotationsInTheListedOrder) {
  // Z then X (R = Rz·Rx): Rx(90°) lifts (0,10,0) to (0,0,10), Rz leaves it.
  const Poses zx = compute_world_positions(
      read_bvh(two_joint_bvh("Zrotation Xrotation Yrotation", "0 0 0 90 90 0"), "f"));
  EXPECT_TRUE(zx.at(0, 1).isApprox(Eigen::Vector3d(0, 0, 10), kTolerance))
      << zx.at(0, 1).transpose();
  // X then Z (R = Rx·Rz): Rz(90°) turns it to (-10,0,0), Rx leaves it.
  const Poses xz = compute_world_positions(
      read_bvh(two_joint_bvh("Xrotation Zrotation Yrotation", "0 0 0 90 90 0"), "f"));
  EXPECT_TRUE(xz.at(0, 1).isApprox(Eigen::Vector3d(-10, 0, 0), kTolerance))
      << xz.at(0, 1).transpose();
}

TEST(ForwardKinematics, PositionChannelsReplaceTheOffset) {
  const std::string text =
      "HIERARCHY\nROOT Root\n{\n OFFSET 0 0 0\n CHANNELS 3 Zrotation Xrotation Yrotation\n"
      " JOINT Hips\n {\n  OFFSET 100 200 300\n  CHANNELS 6 Xposition Yposition Zposition Zrotation "
      "Xrotation Yrotation\n  End Site\n  {\n   OFFSET 0 1 0\n  }\n }\n}\n"
      "MOTION\nFrames: 2\nFrame Time: 0.1\n0 0 0 5 0 0 0 0 0\n90 0 0 5 0 0 0 0 0\n";
  const Poses poses = compute_world_positions(read_bvh(text, "f"));
  // Frame 0: Hips at its channel translation (5, 0, 0), not 100 + 5.
  EXPECT_TRUE(poses.at(0, 1).isApprox(Eigen::Vector3d(5, 0, 0), kTolerance));
  // Frame 1: the root's Rz(90°) turns that translation to (0, 5, 0).
  EXPECT_TRUE(poses.at(1, 1).isApprox(Eigen::Vector3d(0, 5, 0), kTolerance));
  EXPECT_TRUE(poses.at(1, 2).isApprox(Eigen::Vector3d(-1, 5, 0), kTolerance));
}

TEST(ForwardKinematics, MarksBonesHelperLinksAndPoints) {
  // Root → Hips: Hips walks away from the root (a helper link, as Bandai's
  // joint_Root). Hips → Spine: a bone. Spine → Point: zero length.
  const std::string text =
      "HIERARCHY\nROOT Root\n{\n OFFSET 0 0 0\n CHANNELS 0\n"
      " JOINT Hips\n {\n  OFFSET 0 90 0\n  CHANNELS 6 Xposition Yposition Zposition Zrotation "
      "Xrotation Yrotation\n  JOINT Spine\n  {\n   OFFSET 0 20 0\n   CHANNELS 3 Zrotation "
      "Xrotation "
      "Yrotation\n   JOINT Point\n   {\n    OFFSET 0 0 0\n    CHANNELS 0\n   }\n  }\n }\n}\n"
      "MOTION\nFrames: 3\nFrame Time: 0.1\n0 90 0 0 0 0 0 0 0\n50 90 0 0 0 0 30 0 0\n"
      "100 90 0 0 0 0 60 0 0\n";
  const Poses poses = compute_world_positions(read_bvh(text, "f"));
  EXPECT_EQ(poses.is_bone, (std::vector<std::uint8_t>{0, 0, 1, 0}));
  EXPECT_EQ(poses.is_helper_link, (std::vector<std::uint8_t>{0, 1, 0, 0}));
}

TEST(ForwardKinematics, PosesOnlyTheFramesAsked) {
  const std::string text =
      two_joint_bvh("Zrotation Xrotation Yrotation", "0 0 0 0 0 0\n1 0 0 0 0 0\n2 0 0 0 0 0");
  std::string three = text;
  three.replace(three.find("Frames: 1"), 9, "Frames: 3");
  const Motion motion = read_bvh(three, "f");
  const std::vector<int> frames{2, 0};
  const Poses poses = compute_world_positions(motion, frames);
  ASSERT_EQ(poses.frame_count, 2);
  EXPECT_EQ(poses.at(0, 0).x(), 2.0);
  EXPECT_EQ(poses.at(1, 0).x(), 0.0);
}

TEST(ForwardKinematics, RefusesAbsurdlyLargePoses) {
  // 20 million frames of nothing but end sites: 1 byte a frame in the
  // file (an empty line), 120 bytes a frame in memory.
  std::string text = "HIERARCHY\nROOT R\n{\n OFFSET 0 0 0\n CHANNELS 0\n";
  for (int i = 0; i < 4; ++i) text += " End Site\n {\n  OFFSET 0 1 0\n }\n";
  text += "}\nMOTION\nFrames: 20000000\nFrame Time: 0.01\n";
  text += std::string(20000000, '\n');
  const Motion motion = read_bvh(text, "huge.bvh");
  EXPECT_EQ(motion.frame_count, 20000000);
  EXPECT_THROW(compute_world_positions(motion), InputError);
}

}  // namespace
}  // namespace dyncomic
