#include "dyncomic/motion/normalize.h"

#include <gtest/gtest.h>

#include "dyncomic/motion/frame_sampling.h"

#include "procedural/procedural_motion.h"
#include "support/motion_files.h"
#include "support/shared_data.h"

namespace dyncomic {
namespace {

// The procedural figure (y-up, cm) wrapped in a root that turns it so that
// `rotation` (a BVH rotation channel line and values) makes another axis up.
Poses procedural_turned(const std::string& channels, const std::string& values) {
  std::string text = examples::procedural_bvh({examples::WalkPath::kStraight, 2.0, 0.0, 30.0});
  text.replace(0, std::string("HIERARCHY\n").size(),
               "HIERARCHY\nROOT Turn\n{\nOFFSET 0 0 0\nCHANNELS 3 " + channels + "\n");
  text.replace(text.find("ROOT Hips"), 4, "JOINT");
  text.insert(text.find("MOTION"), "}\n");
  for (std::size_t at = text.find("Frame Time:");
       (at = text.find('\n', at)) != std::string::npos;) {
    if (at + 1 >= text.size()) break;
    text.insert(at + 1, values + " ");
    at += values.size() + 2;
  }
  return testing::load_poses_from_text(text, "turned.bvh", testing::file_space());
}

TEST(Normalize, DetectsEveryUpAxisFromTheAnimatedBody) {
  struct Case {
    const char* channels;
    const char* values;
    UpAxis expected;
  } cases[] = {
      {"Xrotation Yrotation Zrotation", "0 0 0", UpAxis::kPosY},
      {"Xrotation Yrotation Zrotation", "90 0 0", UpAxis::kPosZ},
      {"Xrotation Yrotation Zrotation", "-90 0 0", UpAxis::kNegZ},
      {"Xrotation Yrotation Zrotation", "180 0 0", UpAxis::kNegY},
      {"Zrotation Yrotation Xrotation", "-90 0 0", UpAxis::kPosX},
      {"Zrotation Yrotation Xrotation", "90 0 0", UpAxis::kNegX},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(std::string(c.channels) + " " + c.values);
    const Poses poses = procedural_turned(c.channels, c.values);
    EXPECT_EQ(detect_up_axis(poses), c.expected);
    // Normalising undoes the turn: the figure stands on y again, as tall as ever.
    const Poses normalized = normalize_poses(poses);
    EXPECT_TRUE(normalized.y_up);
    EXPECT_EQ(normalized.file_up, c.expected);
    EXPECT_NEAR(normalized.body_height, 170, 10);
    EXPECT_EQ(normalized.unit_guess, LengthUnit::kCentimetre);
    const int head = 5;  // Turn, Hips, Spine, Chest, Neck, Head
    ASSERT_EQ(normalized.joint_names[head], "Head");
    EXPECT_GT(normalized.at(0, head).y(), 140);
  }
}

TEST(Normalize, AnOverrideWins) {
  const Poses poses = procedural_turned("Xrotation Yrotation Zrotation", "0 0 0");
  const Poses normalized = normalize_poses(poses, UpAxis::kPosZ);
  EXPECT_EQ(normalized.file_up, UpAxis::kPosZ);
  // (x, y, z) → (x, z, -y): the head, at y ≈ 150 in the file, goes to z ≈ -150.
  EXPECT_LT(normalized.at(0, 5).z(), -140);
}

TEST(Normalize, NamesAxesBothWays) {
  for (UpAxis axis :
       {UpAxis::kPosX, UpAxis::kNegX, UpAxis::kPosY, UpAxis::kNegY, UpAxis::kPosZ, UpAxis::kNegZ}) {
    EXPECT_EQ(parse_up_axis(to_string(axis)), axis);
  }
  EXPECT_EQ(parse_up_axis("+Z"), UpAxis::kPosZ);
  EXPECT_EQ(parse_up_axis("up"), std::nullopt);
  EXPECT_TRUE(up_vector(UpAxis::kNegZ).isApprox(Eigen::Vector3d(0, 0, -1)));
}

// Every threshold of the method is relative to the body height: a skeleton
// with no body to measure still gets a positive one, and keeps y up.
TEST(Normalize, ALoneJointGetsAPositiveHeight) {
  const std::string text =
      "HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\nCHANNELS 3 Xposition Yposition Zposition\n}\n"
      "MOTION\nFrames: 3\nFrame Time: 0.1\n0 0 0\n1 0 0\n2 0 0\n";
  const Poses moving = testing::load_poses_from_text(text, "one.bvh");
  EXPECT_EQ(moving.file_up, UpAxis::kPosY);
  EXPECT_DOUBLE_EQ(moving.body_height, 2.0);  // the extent of its path
  const std::string still = text.substr(0, text.find("0 0 0\n1")) + "0 0 0\n0 0 0\n0 0 0\n";
  EXPECT_DOUBLE_EQ(testing::load_poses_from_text(still, "still.bvh").body_height, 1.0);
}

TEST(FrameSampling, SpreadsFramesEvenlyWithBothEnds) {
  EXPECT_EQ(sample_frames(5, 10), (std::vector<int>{0, 1, 2, 3, 4}));
  EXPECT_EQ(sample_frames(11, 3), (std::vector<int>{0, 5, 10}));
  EXPECT_EQ(sample_frames(0, 3), (std::vector<int>{}));
  EXPECT_EQ(sample_frames(100, 1), (std::vector<int>{0}));
  const auto many = sample_frames(1000000, kAnalysisFrames);
  ASSERT_EQ(many.size(), static_cast<std::size_t>(kAnalysisFrames));
  EXPECT_EQ(many.back(), 999999);
  EXPECT_TRUE(std::is_sorted(many.begin(), many.end()));
}

// data/zup/131_02_zup.bvh is 131_02.bvh wrapped in a root turning it +90°
// about x: normalised, both must give the same positions.
TEST(NormalizeRealData, ZUpCopyNormalisesToItsYUpSource) {
  DYNCOMIC_REQUIRE_SHARED_DATA();
  const auto data = testing::shared_data_dir();
  const Poses source = testing::load_poses(data / "cmu-131/131_02.bvh");
  const Poses turned = testing::load_poses(data / "zup/131_02_zup.bvh");
  EXPECT_EQ(source.file_up, UpAxis::kPosY);
  EXPECT_EQ(turned.file_up, UpAxis::kPosZ);
  ASSERT_EQ(turned.joint_count(), source.joint_count() + 1);  // the wrapping root
  ASSERT_EQ(turned.frame_count, source.frame_count);
  EXPECT_NEAR(turned.body_height, source.body_height, 1e-6 * source.body_height);
  double worst = 0;
  for (int f = 0; f < source.frame_count; f += 7)
    for (int j = 0; j < source.joint_count(); ++j)
      worst = std::max(worst, (turned.at(f, j + 1) - source.at(f, j)).norm());
  EXPECT_LT(worst, 1e-4 * source.body_height);
}

// cmu-cc's rest pose is z-up, but its root rotation turns the body y-up in
// every frame: the up axis must come from the animated body.
TEST(NormalizeRealData, JudgesTheMotionNotTheRestPose) {
  DYNCOMIC_REQUIRE_SHARED_DATA();
  for (const auto& path : testing::shared_bvh_files("cmu-cc")) {
    SCOPED_TRACE(path.string());
    const Poses poses = testing::load_poses(path);
    EXPECT_EQ(poses.file_up, UpAxis::kPosY);
    EXPECT_EQ(poses.unit_guess, LengthUnit::kCentimetre);
  }
}

TEST(NormalizeRealData, GuessesUnitsFromBodyHeight) {
  DYNCOMIC_REQUIRE_SHARED_DATA();
  const auto data = testing::shared_data_dir();
  const Poses cmu = testing::load_poses(data / "cmu-131/131_01.bvh");
  EXPECT_EQ(cmu.unit_guess, LengthUnit::kCmuUnit);
  EXPECT_NEAR(cmu.body_height, 24, 3);  // about 1.4 m to the head joint, in 5.64 cm units
  const Poses bandai = testing::load_poses(data / "bandai-1/data/dataset-1_walk_normal_001.bvh");
  EXPECT_EQ(bandai.unit_guess, LengthUnit::kCentimetre);
  // Bandai's joint_Root stays at the origin while the body walks away: a
  // helper link, left out of the body.
  EXPECT_EQ(bandai.joint_names[1], "Hips");
  EXPECT_TRUE(bandai.is_helper_link[1]);
  EXPECT_FALSE(bandai.is_bone[1]);
  EXPECT_TRUE(bandai.is_bone[2]);
}

}  // namespace
}  // namespace dyncomic
