// The motions shipped in examples/ are what the procedural generator writes.
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "dyncomic/motion/normalize.h"

#include "procedural/procedural_motion.h"
#include "procedural/shipped_examples.h"
#include "support/motion_files.h"

namespace dyncomic {
namespace {

TEST(ShippedExamples, AreWhatTheGeneratorWrites) {
  for (const auto& example : examples::shipped_examples()) {
    SCOPED_TRACE(example.file_name);
    std::ifstream file(std::string(DYNCOMIC_SOURCE_DIR) + "/examples/" + example.file_name,
                       std::ios::binary);
    ASSERT_TRUE(file) << "run make_examples to write it";
    std::stringstream shipped;
    shipped << file.rdbuf();
    EXPECT_EQ(shipped.str(), examples::procedural_bvh(example.spec))
        << "regenerate with: build/examples/make_examples examples";
  }
}

TEST(ProceduralMotion, IsAnUprightFigureInCentimetresWalkingItsPath) {
  const std::string text =
      examples::procedural_bvh({examples::WalkPath::kCircle, 6.0, 2.0, 30.0, 2.0});
  const Poses poses = testing::load_poses_from_text(text, "circle.bvh");
  EXPECT_EQ(poses.frame_count, 240);
  EXPECT_EQ(poses.file_up, UpAxis::kPosY);
  EXPECT_NEAR(poses.body_height, 172, 8);
  // The root stays on a circle of radius 2 m around (200, 0) cm.
  for (int f = 0; f < 180; f += 10) {
    const Eigen::Vector3d& hips = poses.at(f, 0);
    EXPECT_NEAR(std::hypot(hips.x() - 200, hips.z()), 200, 1) << f;
  }
  EXPECT_EQ(text, examples::procedural_bvh({examples::WalkPath::kCircle, 6.0, 2.0, 30.0, 2.0}));
}

}  // namespace
}  // namespace dyncomic
