#include "dyncomic/snapshot/body_analysis.h"

#include <gtest/gtest.h>

#include "dyncomic/common/error.h"
#include "dyncomic/snapshot/segmentation.h"
#include "dyncomic/snapshot/snapshot_builder.h"

#include "test_poses.h"

namespace dyncomic {
namespace {

using testing::procedural_walk;

TEST(BodyAnalysis, IsTheBodyModelAndTheCloudsOfEveryFrame) {
  const Poses poses = procedural_walk(examples::WalkPath::kStraight, 2.0);
  const BodyAnalysis analysis = analyze_body(poses);
  EXPECT_EQ(analysis.body.points, make_body_model(poses).points);
  ASSERT_EQ(analysis.clouds.size(), poses.frame_count);
  for (int f = 0; f < poses.frame_count; f += 17) EXPECT_EQ(analysis.clouds.frames[f], f);
  EXPECT_EQ(analysis.clouds.point_count, analysis.body.point_count());
}

// Normalised poses are a contract every build checks (not an assert): poses
// in a file's own axes, or with no body height, are refused by name.
TEST(BodyAnalysis, PosesThatAreNotNormalisedAreARequestError) {
  Poses file_space = procedural_walk(examples::WalkPath::kStraight, 1.0);
  file_space.y_up = false;
  Poses no_height = procedural_walk(examples::WalkPath::kStraight, 1.0);
  no_height.body_height = 0;
  for (const Poses* poses : {&file_space, &no_height}) {
    try {
      analyze_body(*poses);
      ADD_FAILURE() << "no error";
    } catch (const RequestError& e) {
      EXPECT_EQ(e.field(), "poses");
      EXPECT_EQ(e.value(), poses->source);
    }
    EXPECT_THROW(make_body_model(*poses), RequestError);
    EXPECT_THROW(segment_monotonic(*poses, BodyModel{}), RequestError);
  }
}

TEST(BodyAnalysis, ASnapshotOutsideThePosesIsARequestError) {
  const Poses poses = procedural_walk(examples::WalkPath::kStraight, 1.0);
  const BodyAnalysis analysis = analyze_body(poses);
  const std::vector<int> pool{0};
  const SnapshotContext context(analysis, pool);
  try {
    make_snapshot(poses, {0, poses.frame_count}, context);
    ADD_FAILURE() << "no error";
  } catch (const RequestError& e) {
    EXPECT_EQ(e.field(), "range");
    EXPECT_EQ(e.value(), "0:" + std::to_string(poses.frame_count));
  }
}

}  // namespace
}  // namespace dyncomic
