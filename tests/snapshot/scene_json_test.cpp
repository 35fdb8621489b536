#include "dyncomic/snapshot/scene_json.h"

#include <gtest/gtest.h>

#include "dyncomic/common/error.h"
#include "dyncomic/snapshot/body_analysis.h"
#include "dyncomic/snapshot/snapshot_builder.h"

#include "snapshot/test_poses.h"

namespace dyncomic {
namespace {

// A real snapshot of the procedural walk: its scene, written and read back.
Scene2D walk_scene(std::vector<std::string>& names) {
  const Poses poses = testing::procedural_walk(examples::WalkPath::kCircle, 3.0);
  names = poses.joint_names;
  const BodyAnalysis body = analyze_body(poses);
  const std::vector<int> pool{0, 60, 120, 179};
  SnapshotContext context(body, pool);
  return make_scene(poses, body.body, make_snapshot(poses, {0, 179}, context));
}

TEST(SceneJson, IsTheSceneItselfAndReadsBackLosslessly) {
  std::vector<std::string> names;
  const Scene2D scene = walk_scene(names);
  const auto json = scene_json(scene, names);
  // The schema's top level (docs/scene-format.md).
  EXPECT_EQ(json["size"].size(), 2u);
  ASSERT_EQ(json["subjects"].size(), 1u);
  const auto& subject = json["subjects"][0];
  EXPECT_EQ(subject["key_poses"].size(), scene.subjects[0].key_poses.size());
  EXPECT_EQ(subject["key_poses"][0]["bones"][0].size(), 6u);      // x1 y1 x2 y2 depth side
  EXPECT_EQ(subject["key_poses"][0]["head"].size(), 3u);          // x y radius
  EXPECT_EQ(subject["trajectories"][0]["points"][0].size(), 3u);  // x y frame
  EXPECT_TRUE(subject["trajectories"][0]["joint"].is_string());
  // Whole numbers throughout, so the text is exact.
  EXPECT_TRUE(json["size"][0].is_number_integer());
  EXPECT_TRUE(subject["key_poses"][0]["bones"][0][0].is_number_integer());

  const Scene2D back = scene_from_json(nlohmann::json::parse(json.dump()), names);
  EXPECT_EQ(back.size, scene.size);
  EXPECT_EQ(back.floor_y, scene.floor_y);
  ASSERT_EQ(back.subjects.size(), scene.subjects.size());
  const auto& a = scene.subjects[0];
  const auto& b = back.subjects[0];
  EXPECT_EQ(b.travel, a.travel);
  ASSERT_EQ(b.key_poses.size(), a.key_poses.size());
  for (std::size_t k = 0; k < a.key_poses.size(); ++k) {
    EXPECT_EQ(b.key_poses[k].frame, a.key_poses[k].frame);
    EXPECT_EQ(b.key_poses[k].ghost, a.key_poses[k].ghost);
    ASSERT_EQ(b.key_poses[k].bones.size(), a.key_poses[k].bones.size());
    for (std::size_t i = 0; i < a.key_poses[k].bones.size(); ++i) {
      EXPECT_EQ(b.key_poses[k].bones[i].from, a.key_poses[k].bones[i].from);
      EXPECT_EQ(b.key_poses[k].bones[i].to, a.key_poses[k].bones[i].to);
      EXPECT_EQ(b.key_poses[k].bones[i].depth, a.key_poses[k].bones[i].depth);
      EXPECT_EQ(b.key_poses[k].bones[i].side, a.key_poses[k].bones[i].side);
    }
    ASSERT_TRUE(b.key_poses[k].head.has_value());
    EXPECT_EQ(b.key_poses[k].head->centre, a.key_poses[k].head->centre);
    EXPECT_EQ(b.key_poses[k].head->radius, a.key_poses[k].head->radius);
    EXPECT_EQ(b.key_poses[k].head->nose, a.key_poses[k].head->nose);
  }
  ASSERT_EQ(b.trajectories.size(), a.trajectories.size());
  for (std::size_t t = 0; t < a.trajectories.size(); ++t) {
    EXPECT_EQ(b.trajectories[t].joint, a.trajectories[t].joint);
    EXPECT_EQ(b.trajectories[t].arrow, a.trajectories[t].arrow);
    EXPECT_EQ(b.trajectories[t].points, a.trajectories[t].points);
    EXPECT_EQ(b.trajectories[t].frames, a.trajectories[t].frames);
  }
}

TEST(SceneJson, AnObjectOffTheSchemaIsARequestError) {
  const std::vector<std::string> names{"a"};
  try {
    scene_from_json(nlohmann::json::parse(R"({"size": [10, 10], "subjects": []})"), names);
    FAIL() << "no floor";
  } catch (const RequestError& e) {
    EXPECT_EQ(e.field(), "scene");
  }
}

}  // namespace
}  // namespace dyncomic
