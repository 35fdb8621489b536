// What the comics of real motions show a reader (docs/method.md, "What the
// pictures show"): trajectories that move, travel that reads left to
// right, every subject with its head and trajectories. Measured on the
// pictures (Scene2D, what `dyncomic tree --scenes` writes) of the trees of
// every motion under ../shared/data, and of two-subject files joined at test
// time. bench/snapshot/picture_report prints the same numbers per dataset.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "dyncomic/compose/complexity_cuts.h"
#include "dyncomic/compose/page_planner.h"
#include "dyncomic/snapshot/snapshot_builder.h"
#include "dyncomic/snapshot/trajectory_selection.h"
#include "dyncomic/tree/tree_builder.h"

#include "support/motion_files.h"
#include "support/shared_data.h"
#include "support/two_subjects.h"

namespace dyncomic {
namespace {

// A drawn trajectory that moves less than this share of the most-moving
// body point's path says nothing (unless only one body part moves at all).
constexpr double kStillShare = 0.05;
// Motions and panels that travel (body heights on the floor).
constexpr double kTravellingMotion = 1.0;
constexpr double kTravellingPanel = 0.25;

struct RealMotion {
  std::string name;  // relative to ../shared/data
  Poses poses;
  BodyAnalysis body;
  SnapshotTree tree;
};

const std::vector<RealMotion>& real_motions() {
  static const std::vector<RealMotion> motions = [] {
    std::vector<RealMotion> result;
    const auto root = testing::shared_data_dir();
    for (const auto& path : testing::shared_bvh_files()) {
      RealMotion m;
      m.name = std::filesystem::relative(path, root).string();
      m.poses = testing::load_poses(path);
      m.body = analyze_body(m.poses);
      m.tree = build_snapshot_tree(m.poses, m.body);
      result.push_back(std::move(m));
    }
    return result;
  }();
  return motions;
}

// A body point's path over `range`, on frames at most 1/30 s apart (what a
// reader sees of a path, without sensor jitter).
double path_length(const Poses& poses, int joint, FrameRange range) {
  const int step = std::max(1, static_cast<int>(std::lround((1.0 / 30) / poses.frame_time)));
  double length = 0;
  int previous = range.first;
  for (int f = range.first + step;; f += step) {
    const int frame = std::min(f, range.last);
    length += (poses.at(frame, joint) - poses.at(previous, joint)).norm();
    previous = frame;
    if (frame == range.last) break;
  }
  return length;
}

// Along-the-bones distances between joints (frame 0; helper links count
// 0); infinite across subjects.
std::vector<std::vector<double>> bone_distances(const Poses& poses) {
  const int n = poses.joint_count();
  std::vector<std::vector<double>> d(n, std::vector<double>(n, INFINITY));
  for (int j = 0; j < n; ++j) d[j][j] = 0;
  for (int j = 0; j < n; ++j) {
    const int p = poses.parents[j];
    if (p < 0) continue;
    const double l = poses.is_bone[j] ? (poses.at(0, j) - poses.at(0, p)).norm() : 0.0;
    d[j][p] = d[p][j] = l;
  }
  for (int k = 0; k < n; ++k)
    for (int i = 0; i < n; ++i)
      if (std::isfinite(d[i][k]))
        for (int j = 0; j < n; ++j) d[i][j] = std::min(d[i][j], d[i][k] + d[k][j]);
  return d;
}

Eigen::Vector3d floor_travel(const Poses& poses, const BodyModel& body, FrameRange range,
                             int subject = -1) {
  Eigen::Vector3d travel = Eigen::Vector3d::Zero();
  double total = 0;
  for (int k = 0; k < body.point_count(); ++k) {
    if (subject >= 0 && body.point_subject[k] != subject) continue;
    travel += body.weights[k] *
              (poses.at(range.last, body.points[k]) - poses.at(range.first, body.points[k]));
    total += body.weights[k];
  }
  travel /= total;
  travel.y() = 0;
  return travel;
}

TEST(Pictures, DrawnTrajectoriesMoveWheneverTwoBodyPartsDo) {
  DYNCOMIC_REQUIRE_SHARED_DATA();
  int drawn = 0, still = 0;
  for (const RealMotion& m : real_motions()) {
    SCOPED_TRACE(m.name);
    const BodyModel& body = m.body.body;
    const auto apart = bone_distances(m.poses);
    for (const SnapshotNode& node : m.tree.nodes) {
      const FrameRange range = node.snapshot.range;
      std::vector<double> paths;
      for (int j : body.points) paths.push_back(path_length(m.poses, j, range));
      const double most = *std::max_element(paths.begin(), paths.end());
      bool two_parts = false;
      for (int a = 0; a < body.point_count() && !two_parts; ++a)
        for (int b = a + 1; b < body.point_count() && !two_parts; ++b)
          two_parts = paths[a] >= kStillShare * most && paths[b] >= kStillShare * most &&
                      apart[body.points[a]][body.points[b]] >=
                          kBodyPartSeparationFraction * m.poses.body_height;
      for (int joint : node.snapshot.trajectory_joints) {
        ++drawn;
        if (two_parts && path_length(m.poses, joint, range) < kStillShare * most) {
          ++still;
          ADD_FAILURE() << "frames " << range.first << "-" << range.last << ": "
                        << m.poses.joint_names[joint] << " barely moves";
        }
      }
    }
  }
  EXPECT_GT(drawn, 6000);
  EXPECT_EQ(still, 0);
}

TEST(Pictures, TravelReadsLeftToRight) {
  DYNCOMIC_REQUIRE_SHARED_DATA();
  std::map<std::string, std::pair<int, int>> panels;  // dataset → (reading, travelling)
  int travelling = 0;
  for (const RealMotion& m : real_motions()) {
    SCOPED_TRACE(m.name);
    const BodyModel& body = m.body.body;
    const double h = m.poses.body_height;
    const Snapshot& root = m.tree.nodes[m.tree.root].snapshot;
    if (floor_travel(m.poses, body, root.range).norm() < kTravellingMotion * h) continue;
    ++travelling;
    // The root's picture: its subject's travel goes to the right.
    EXPECT_GT(make_scene(m.poses, body, root).subjects[0].travel.x(), 0);
    auto& [reading, count] = panels[m.name.substr(0, m.name.find('/'))];
    for (int n : cut_by_threshold(m.tree, kDefaultComplexityThreshold).nodes) {
      const Snapshot& s = m.tree.nodes[n].snapshot;
      if (floor_travel(m.poses, body, s.range).norm() < kTravellingPanel * h) continue;
      ++count;
      if (make_scene(m.poses, body, s).subjects[0].travel.x() > 0) {
        ++reading;
        continue;
      }
      // Where a travelling panel reads right to left, the view from the
      // other side of the body lies outside §4.3's cone (docs/method.md,
      // "Left to right": a walk there and back).
      const Eigen::Vector3d other(-s.view_direction.x(), s.view_direction.y(),
                                  -s.view_direction.z());
      EXPECT_LT(other.dot(root.view_direction), 0)
          << "frames " << s.range.first << "-" << s.range.last;
    }
  }
  EXPECT_GT(travelling, 100);
  int reading = 0, count = 0;
  for (const auto& [dataset, counts] : panels) reading += counts.first, count += counts.second;
  EXPECT_GE(reading, 0.95 * count);
}

// Pages read right to left (manga order, <page reading="rtl">): the walks
// to the left and to the right of bandai-1 read right to left, the whole
// motion and every travelling panel of its default comic.
TEST(Pictures, TravelReadsRightToLeftOnRightToLeftPages) {
  DYNCOMIC_REQUIRE_SHARED_DATA();
  const auto dir = testing::shared_data_dir() / "bandai-1/data";
  int travelling = 0;
  for (const char* direction : {"walk-left", "walk-right"}) {
    for (const char* style : {"normal", "happy", "old", "tired"}) {
      const std::string name = std::string("dataset-1_") + direction + "_" + style + "_001.bvh";
      SCOPED_TRACE(name);
      const Poses poses = testing::load_poses(dir / name);
      const BodyAnalysis body = analyze_body(poses);
      const SnapshotTree tree = build_snapshot_tree(poses, body, {.right_to_left = true});
      const double h = poses.body_height;
      const Snapshot& root = tree.nodes[tree.root].snapshot;
      ASSERT_GE(floor_travel(poses, body.body, root.range).norm(), kTravellingMotion * h);
      EXPECT_LT(make_scene(poses, body.body, root).subjects[0].travel.x(), 0);
      for (int n : cut_by_threshold(tree, kDefaultComplexityThreshold).nodes) {
        const Snapshot& s = tree.nodes[n].snapshot;
        if (floor_travel(poses, body.body, s.range).norm() < kTravellingPanel * h) continue;
        ++travelling;
        EXPECT_LT(make_scene(poses, body.body, s).subjects[0].travel.x(), 0)
            << "frames " << s.range.first << "-" << s.range.last;
      }
    }
  }
  EXPECT_GE(travelling, 8);
}

// Two bandai-1 clips side by side as two ROOTs, the second 1.5 m along x.
struct TwoSubjects {
  Poses poses;
  BodyAnalysis body;
  SnapshotTree tree;
};

TwoSubjects two_subjects(const char* a, const char* b) {
  const auto dir = testing::shared_data_dir() / "bandai-1/data";
  const auto path = testing::joined_subjects(dir / a, dir / b, 150);
  TwoSubjects t;
  if (path.empty()) return t;
  t.poses = testing::load_poses(path);
  t.body = analyze_body(t.poses);
  t.tree = build_snapshot_tree(t.poses, t.body);
  return t;
}

TEST(Pictures, EverySubjectHasItsHeadAndItsTrajectories) {
  DYNCOMIC_REQUIRE_SHARED_DATA();
  for (const auto& [a, b] :
       {std::pair{"dataset-1_walk_normal_001.bvh", "dataset-1_byebye_normal_001.bvh"},
        std::pair{"dataset-1_bye_normal_001.bvh", "dataset-1_guide_normal_001.bvh"},
        std::pair{"dataset-1_walk-left_normal_001.bvh", "dataset-1_walk_happy_001.bvh"}}) {
    SCOPED_TRACE(std::string(a) + " + " + b);
    const TwoSubjects t = two_subjects(a, b);
    if (t.poses.frame_count == 0) GTEST_SKIP() << "python3 is missing (bench/join_subjects.py)";
    const BodyModel& body = t.body.body;
    ASSERT_EQ(body.subject_count, 2);
    for (const SnapshotNode& node : t.tree.nodes) {
      const Scene2D scene = make_scene(t.poses, body, node.snapshot);
      ASSERT_EQ(scene.subjects.size(), 2u);
      for (const auto& subject : scene.subjects) {
        EXPECT_EQ(subject.key_poses.size(), node.snapshot.key_frames.size());
        for (const auto& pose : subject.key_poses) EXPECT_TRUE(pose.head.has_value());
      }
    }
    // A panel of the default comic where both move shows a trajectory of each.
    int both_move = 0, both_shown = 0;
    for (int n : cut_by_threshold(t.tree, kDefaultComplexityThreshold).nodes) {
      const Snapshot& s = t.tree.nodes[n].snapshot;
      bool moves[2] = {false, false};
      for (int k = 0; k < body.point_count(); ++k)
        if (path_length(t.poses, body.points[k], s.range) > 0.1 * t.poses.body_height)
          moves[body.point_subject[k]] = true;
      if (!moves[0] || !moves[1]) continue;
      ++both_move;
      const Scene2D scene = make_scene(t.poses, body, s);
      if (!scene.subjects[0].trajectories.empty() && !scene.subjects[1].trajectories.empty())
        ++both_shown;
    }
    EXPECT_GE(both_move, 1);
    EXPECT_GE(both_shown, 1);
  }
}

}  // namespace
}  // namespace dyncomic
