#include "dyncomic/snapshot/snapshot_builder.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "dyncomic/snapshot/segmentation.h"

#include "snapshot/test_poses.h"
#include "support/shared_data.h"

namespace dyncomic {
namespace {

using testing::blank_poses;
using testing::figure_names;
using testing::figure_parents;
using testing::set_figure;

std::vector<int> pool_of(const Poses& poses) {
  std::vector<int> pool{0};
  for (const FrameRange& s : segment_monotonic(poses, make_body_model(poses)))
    if (s.last != 0) pool.push_back(s.last);
  return pool;
}

bool inside(const Scene2D& scene, const Eigen::Vector2d& p) {
  return p.x() >= 0 && p.x() <= scene.size.x() && p.y() >= 0 && p.y() <= scene.size.y();
}

bool whole(const Eigen::Vector2d& p) {
  return p.x() == std::round(p.x()) && p.y() == std::round(p.y());
}

std::vector<const Scene2D::Trajectory*> trajectories_of(const Scene2D& scene) {
  std::vector<const Scene2D::Trajectory*> all;
  for (const auto& subject : scene.subjects)
    for (const auto& t : subject.trajectories) all.push_back(&t);
  return all;
}

void expect_valid_scene(const Poses&, const BodyModel& body, const Snapshot& snapshot,
                        const Scene2D& scene) {
  ASSERT_EQ(static_cast<int>(scene.subjects.size()), body.subject_count);
  const auto lines = trajectories_of(scene);
  ASSERT_EQ(lines.size(), 2u);
  for (int t = 0; t < 2; ++t) {
    const auto& trajectory = *lines[t];
    EXPECT_EQ(trajectory.joint, snapshot.trajectory_joints[t]);
    ASSERT_EQ(trajectory.points.size(), trajectory.frames.size());
    ASSERT_GE(trajectory.points.size(), 1u);
    EXPECT_EQ(trajectory.frames.front(), snapshot.range.first);
    EXPECT_EQ(trajectory.frames.back(), snapshot.range.last);
    EXPECT_TRUE(std::is_sorted(trajectory.frames.begin(), trajectory.frames.end()));
    for (const auto& p : trajectory.points) EXPECT_TRUE(inside(scene, p) && whole(p));
  }
  std::size_t bones = 0;
  for (int s = 0; s < body.subject_count; ++s) {
    const auto& subject = scene.subjects[s];
    ASSERT_EQ(subject.key_poses.size(), snapshot.key_frames.size());
    for (std::size_t k = 0; k < subject.key_poses.size(); ++k) {
      const auto& pose = subject.key_poses[k];
      EXPECT_EQ(pose.frame, snapshot.key_frames[k]);
      EXPECT_EQ(pose.ghost, static_cast<int>(subject.key_poses.size() - 1 - k));
      if (s == 0) bones += pose.bones.size();
      for (const auto& bone : pose.bones) {
        EXPECT_TRUE(inside(scene, bone.from) && whole(bone.from));
        EXPECT_TRUE(inside(scene, bone.to) && whole(bone.to));
      }
      // Far to near.
      EXPECT_TRUE(std::is_sorted(pose.bones.begin(), pose.bones.end(),
                                 [](const auto& a, const auto& b) { return a.depth < b.depth; }));
      if (body.subjects[s].head >= 0) {
        ASSERT_TRUE(pose.head.has_value());
        EXPECT_NEAR(pose.head->radius, kPictureUnitsPerBodyHeight / 16, 0.51);
        EXPECT_TRUE(
            inside(scene, pose.head->centre + Eigen::Vector2d::Constant(pose.head->radius)));
        EXPECT_TRUE(
            inside(scene, pose.head->centre - Eigen::Vector2d::Constant(pose.head->radius)));
        EXPECT_TRUE(inside(scene, pose.head->nose));
        EXPECT_LE((pose.head->nose - pose.head->centre).norm(),
                  kNoseLengthFraction * pose.head->radius + 1.5);
      }
    }
  }
  if (body.subject_count == 1) {
    EXPECT_EQ(bones, body.bones.size() * snapshot.key_frames.size());
  }
  EXPECT_GT(scene.aspect(), 0.0);
  EXPECT_TRUE(std::isfinite(scene.aspect()));
}

TEST(MakeScene, ProjectsOrthographicallyInPictureUnitsWithDepthTowardsTheEye) {
  // One pose, seen from +z: screen x is world x, screen y world y (picture
  // y down); of two bones the one at larger z is nearer the eye. Body height
  // 1.7: a picture unit is 1.7 mm, the margin 85 mm (50 units).
  Poses poses = blank_poses({"a", "b", "c"}, {-1, 0, 0}, 1);
  testing::position(poses, 0, 0) = {0, 1, 0};
  testing::position(poses, 0, 1) = {1, 1, 0.5};
  testing::position(poses, 0, 2) = {0, 2, -0.5};
  Snapshot snapshot;
  snapshot.range = {0, 0};
  snapshot.view_direction = Eigen::Vector3d::UnitZ();
  snapshot.screen_up = Eigen::Vector3d::UnitY();
  snapshot.trajectory_joints = {1, 2};
  snapshot.key_frames = {0};
  const Scene2D scene = make_scene(poses, make_body_model(poses), snapshot);
  ASSERT_EQ(scene.subjects.size(), 1u);
  ASSERT_EQ(scene.subjects[0].key_poses.size(), 1u);
  const auto& bones = scene.subjects[0].key_poses[0].bones;
  ASSERT_EQ(bones.size(), 2u);
  const double unit = 1.7 / kPictureUnitsPerBodyHeight;
  const double margin = kSceneMarginFraction * kPictureUnitsPerBodyHeight;
  // World x 0..1 and y 1..2 plus the margin; far bone (a→c, depth < 0) first.
  EXPECT_EQ(scene.size,
            Eigen::Vector2d(std::ceil(1 / unit + 2 * margin), std::ceil(1 / unit + 2 * margin)));
  EXPECT_LT(bones[0].depth, bones[1].depth);
  EXPECT_EQ(bones[1].from, Eigen::Vector2d(margin, std::round(1 / unit + margin)));  // a
  EXPECT_EQ(bones[1].to,
            Eigen::Vector2d(std::round(1 / unit + margin), std::round(1 / unit + margin)));
  EXPECT_EQ(bones[0].to, Eigen::Vector2d(margin, margin));  // c, the top
  // A side view has a floor line, at the lowest point (y = 1).
  ASSERT_TRUE(scene.floor_y.has_value());
  EXPECT_EQ(*scene.floor_y, std::round(1 / unit + margin));
  // From straight above: no floor line; x and y follow the snapshot's screen up.
  snapshot.view_direction = Eigen::Vector3d::UnitY();
  snapshot.screen_up = -Eigen::Vector3d::UnitZ();
  const Scene2D top = make_scene(poses, make_body_model(poses), snapshot);
  EXPECT_FALSE(top.floor_y.has_value());
  // c lies at z = -0.5, the top of the picture; b at z = 0.5, its bottom.
  const auto& top_bones = top.subjects[0].key_poses[0].bones;
  for (const auto& bone : top_bones) {
    if (bone.to.x() == margin) {
      EXPECT_EQ(bone.to.y(), margin);
    }
  }
}

TEST(MakeScene, SimplifiesTrajectoriesWithinTolerance) {
  // A figure walking a circle at 60 fps for 4 s: 240 frames, far fewer
  // vertices, none dropped farther than the tolerance (plus rounding) from
  // the polyline.
  Poses poses = blank_poses(figure_names(), figure_parents(), 240);
  for (int f = 0; f < 240; ++f) {
    const double a = f / 240.0 * 2 * std::numbers::pi;
    set_figure(poses, f, Eigen::Vector3d(2 * std::cos(a), 0.95, 2 * std::sin(a)),
               0.3 + 0.2 * std::sin(8 * a));
  }
  Snapshot snapshot;
  snapshot.range = {0, 239};
  snapshot.view_direction = Eigen::Vector3d(0, 1, 1).normalized();
  snapshot.screen_up = Eigen::Vector3d(0, 1, -1).normalized();
  snapshot.trajectory_joints = {0, 4};
  snapshot.key_frames = {239};
  const Scene2D scene = make_scene(poses, make_body_model(poses), snapshot);
  const BodyModel body = make_body_model(poses);
  expect_valid_scene(poses, body, snapshot, scene);
  // The unsimplified projection, in picture units, as make_scene documents
  // it: relative to the picture's top-left corner, found from the first
  // kept vertex of the first line (frame 0 is always kept).
  const Eigen::Vector3d right = snapshot.screen_up.cross(snapshot.view_direction);
  const double scale = kPictureUnitsPerBodyHeight / poses.body_height;
  const double tolerance = kSceneToleranceFraction * kPictureUnitsPerBodyHeight + 1.0;
  const auto lines = trajectories_of(scene);
  const auto project = [&](const Eigen::Vector3d& p) {
    return Eigen::Vector2d(p.dot(right) * scale, -p.dot(snapshot.screen_up) * scale);
  };
  const Eigen::Vector2d offset =
      lines[0]->points.front() - project(poses.at(0, snapshot.trajectory_joints[0]));
  for (int t = 0; t < 2; ++t) {
    const auto& line = *lines[t];
    EXPECT_LT(line.points.size(), 240u);
    EXPECT_GT(line.points.size(), 16u);
    for (int f = 0; f < 240; ++f) {
      const Eigen::Vector2d p = project(poses.at(f, snapshot.trajectory_joints[t])) + offset;
      const auto after = std::lower_bound(line.frames.begin(), line.frames.end(), f);
      const auto i = static_cast<std::size_t>(after - line.frames.begin());
      if (line.frames[i] == f) {
        EXPECT_LT((line.points[i] - p).norm(), 1.0);  // rounding to whole units
        continue;
      }
      const Eigen::Vector2d a = line.points[i - 1], b = line.points[i];
      const double u = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
      EXPECT_LE((a + u * (b - a) - p).norm(), tolerance) << f;
    }
  }
}

TEST(MakeSnapshot, RealMotionsGiveValidSnapshotsAndScenes) {
  DYNCOMIC_REQUIRE_SHARED_DATA();
  for (const char* name : {"cmu-131/131_03.bvh", "cmu-cc/005_02.bvh", "zup/131_02_zup.bvh",
                           "bandai-1/data/dataset-1_kick_normal_001.bvh"}) {
    SCOPED_TRACE(name);
    const Poses poses = testing::load_poses(::dyncomic::testing::shared_data_dir() / name);
    const BodyAnalysis analysis = analyze_body(poses);
    const BodyModel& body = analysis.body;
    const std::vector<int> pool = pool_of(poses);
    SnapshotContext context(analysis, pool);
    const EntireView entire = find_entire_view(poses, context);
    context.entire_view = entire.direction;
    context.top_view_up = entire.top_view_up;
    const int third = poses.frame_count / 3;
    for (FrameRange range : {FrameRange{0, poses.frame_count - 1}, FrameRange{third, 2 * third},
                             FrameRange{0, third}}) {
      const Snapshot s = make_snapshot(poses, range, context);
      EXPECT_EQ(s.range, range);
      EXPECT_NEAR(s.view_direction.norm(), 1.0, 1e-12);
      EXPECT_GE(s.view_direction.dot(entire.direction), -1e-9);
      EXPECT_NEAR(s.screen_up.norm(), 1.0, 1e-12);
      EXPECT_NEAR(s.screen_up.dot(s.view_direction), 0.0, 1e-12);
      ASSERT_FALSE(s.key_frames.empty());
      for (int k : s.key_frames) {
        EXPECT_TRUE(range.contains(k));
        EXPECT_TRUE(std::binary_search(pool.begin(), pool.end(), k));
      }
      for (int j : s.trajectory_joints)
        EXPECT_EQ(std::count(body.points.begin(), body.points.end(), j), 1);
      expect_valid_scene(poses, body, s, make_scene(poses, body, s));
    }
    // The whole motion's snapshot has the whole motion's view.
    const Snapshot all = make_snapshot(poses, {0, poses.frame_count - 1}, context);
    EXPECT_TRUE(all.view_direction.isApprox(entire.direction));
  }
}

TEST(MakeScene, DrawsNoHelperJointsAndNoFaceRig) {
  DYNCOMIC_REQUIRE_SHARED_DATA();
  // bandai-1: joint_Root (index 0) stays at the origin; no bone may reach it.
  {
    const Poses poses = testing::load_poses(::dyncomic::testing::shared_data_dir() /
                                            "bandai-1/data/dataset-1_walk_normal_001.bvh");
    const BodyModel body = make_body_model(poses);
    for (const auto& [parent, child] : body.bones) {
      EXPECT_NE(parent, 0);
      EXPECT_NE(child, 0);
    }
    ASSERT_EQ(body.subjects.size(), 1u);
    EXPECT_GE(body.subjects[0].head, 0);
  }
  // cmu-cc: the Character Creator head carries jaw, eyes, teeth and tongue
  // joints; the head disc stands for them all.
  {
    const Poses poses =
        testing::load_poses(::dyncomic::testing::shared_data_dir() / "cmu-cc/002_01.bvh");
    const BodyModel body = make_body_model(poses);
    const int head = body.subjects.at(0).head;
    ASSERT_GE(head, 0);
    EXPECT_EQ(poses.joint_names[head], "CC_Base_Head");
    for (const auto& [parent, child] : body.bones) {
      for (int j = child; j >= 0; j = poses.parents[j])
        EXPECT_NE(poses.parents[j], head) << poses.joint_names[child];
    }
  }
}

TEST(MakeScene, AspectDoesNotDependOnTheLengthUnit) {
  Poses metres = blank_poses(figure_names(), figure_parents(), 60);
  for (int f = 0; f < 60; ++f) set_figure(metres, f, Eigen::Vector3d(0.02 * f, 0.95, 0), 0.02 * f);
  Poses centimetres = metres;
  for (auto& p : centimetres.positions) p *= 100;
  centimetres.body_height *= 100;
  Snapshot snapshot;
  snapshot.range = {0, 59};
  snapshot.trajectory_joints = {2, 4};
  snapshot.key_frames = {0, 59};
  EXPECT_NEAR(make_scene(metres, make_body_model(metres), snapshot).aspect(),
              make_scene(centimetres, make_body_model(centimetres), snapshot).aspect(), 1e-9);
}

}  // namespace
}  // namespace dyncomic
