#include "dyncomic/snapshot/body_side.h"

#include <gtest/gtest.h>

#include "dyncomic/snapshot/body_model.h"

#include "snapshot/test_poses.h"
#include "support/shared_data.h"

namespace dyncomic {
namespace {

TEST(SideFromName, ReadsTheRigsOfTheDataAndTheCommonConventions) {
  const struct {
    const char* name;
    BodySide side;
  } cases[] = {
      {"Shoulder_L", BodySide::kLeft},      {"UpperArm_R", BodySide::kRight},      // bandai-1
      {"CC_Base_L_Thigh", BodySide::kLeft}, {"CC_Base_R_Hand", BodySide::kRight},  // cmu-cc
      {"LHipJoint", BodySide::kLeft},       {"RThumb", BodySide::kRight},          // CMU
      {"LeftUpLeg", BodySide::kLeft},       {"RightForeArm", BodySide::kRight},
      {"Bip01 R Foot", BodySide::kRight},   {"mixamorig:LeftHand", BodySide::kLeft},
      {"l_elbow", BodySide::kLeft},         {"B_Shoulder_L", BodySide::kLeft},  // joined
      {"lhand", BodySide::kCentre},         {"lowerback", BodySide::kCentre},
      {"Hips", BodySide::kCentre},          {"Head", BodySide::kCentre},
      {"LowerLeg", BodySide::kCentre},      {"End Site", BodySide::kCentre},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    EXPECT_EQ(side_from_name(c.name), c.side);
  }
}

TEST(BodyModel, JointsWithoutASideInTheirNameTakeTheirParents) {
  DYNCOMIC_REQUIRE_SHARED_DATA();
  const Poses poses =
      testing::load_poses(::dyncomic::testing::shared_data_dir() / "cmu-131/131_03.bvh");
  const BodyModel body = make_body_model(poses);
  int lhand = -1, rhand = -1, spine = -1;
  for (int j = 0; j < poses.joint_count(); ++j) {
    if (poses.joint_names[j] == "lhand") lhand = j;
    if (poses.joint_names[j] == "rhand") rhand = j;
    if (poses.joint_names[j] == "lowerback") spine = j;
  }
  ASSERT_GE(lhand, 0);
  EXPECT_EQ(body.joint_side[lhand], BodySide::kLeft);
  EXPECT_EQ(body.joint_side[rhand], BodySide::kRight);
  EXPECT_EQ(body.joint_side[spine], BodySide::kCentre);
  // Every end site is on its parent's side.
  for (int j = 0; j < poses.joint_count(); ++j) {
    if (poses.is_end_site[j]) {
      EXPECT_EQ(body.joint_side[j], body.joint_side[poses.parents[j]]);
    }
  }
  // The limbs attach at the collars and hip joints.
  ASSERT_EQ(body.subjects.size(), 1u);
  std::vector<std::string> left;
  for (int j : body.subjects[0].left_roots) left.push_back(poses.joint_names[j]);
  EXPECT_EQ(left, (std::vector<std::string>{"LHipJoint", "LeftCollar"}));
}

TEST(FacingDirection, IsUpCrossRightMinusLeft) {
  // The test figure faces +z: its left arm at +x, its right at -x.
  Poses poses = testing::blank_poses(testing::figure_names(), testing::figure_parents(), 2);
  testing::set_figure(poses, 0, {0, 0.95, 0}, 0.3);
  // Frame 1: turned 90° to the left (about +y), so facing +x.
  for (int j = 0; j < poses.joint_count(); ++j) {
    const Eigen::Vector3d p = poses.at(0, j);
    testing::position(poses, 1, j) = {p.z(), p.y(), -p.x()};
  }
  const BodyModel body = make_body_model(poses);
  EXPECT_TRUE(facing_direction(poses, body, 0, 0).isApprox(Eigen::Vector3d::UnitZ()));
  EXPECT_TRUE(facing_direction(poses, body, 0, 1).isApprox(Eigen::Vector3d::UnitX()));
  // A rig that names no sides has no facing.
  Poses unnamed = poses;
  for (auto& name : unnamed.joint_names) name = "joint";
  EXPECT_EQ(facing_direction(unnamed, make_body_model(unnamed), 0, 0), Eigen::Vector3d::Zero());
}

}  // namespace
}  // namespace dyncomic
