#include "dyncomic/tree/tree_builder.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "dyncomic/common/error.h"
#include "dyncomic/snapshot/body_model.h"
#include "dyncomic/snapshot/segmentation.h"
#include "dyncomic/tree/tree_json.h"

#include "snapshot/test_poses.h"
#include "support/shared_data.h"

namespace dyncomic {
namespace {

constexpr double kDegree = std::numbers::pi / 180;

// Every structural promise of SnapshotTree (snapshot_tree.h, tree_builder.h).
void check_invariants(const SnapshotTree& tree, const Poses& poses) {
  const int leaves = tree.leaf_count();
  ASSERT_GE(leaves, 1);
  ASSERT_EQ(static_cast<int>(tree.nodes.size()), 2 * leaves - 1);  // 2L − 1 nodes
  EXPECT_EQ(tree.frame_count, poses.frame_count);
  EXPECT_EQ(tree.frame_time, poses.frame_time);
  ASSERT_EQ(tree.root, static_cast<int>(tree.nodes.size()) - 1);
  const SnapshotNode& root = tree.nodes[tree.root];
  EXPECT_EQ(root.snapshot.range, (FrameRange{0, poses.frame_count - 1}));  // root covers all frames
  EXPECT_EQ(root.parent, -1);

  // Leaves first, in time order, tiling the motion: the monotonic segments.
  const std::vector<FrameRange> segments = segment_monotonic(poses, make_body_model(poses));
  ASSERT_EQ(static_cast<int>(segments.size()), leaves);
  for (int i = 0; i < leaves; ++i) {
    EXPECT_TRUE(tree.nodes[i].is_leaf());
    EXPECT_EQ(tree.nodes[i].snapshot.range, segments[i]);
    EXPECT_FALSE(tree.nodes[i].complexity.has_value());
  }
  // The pool: frame 0 and the last frame of every leaf.
  std::vector<int> pool{0};
  for (const FrameRange& s : segments)
    if (s.last != 0) pool.push_back(s.last);
  EXPECT_EQ(tree.key_frame_pool, pool);

  const BodyModel body = make_body_model(poses);
  std::vector<int> parents_seen(tree.nodes.size(), 0);
  for (int i = 0; i < static_cast<int>(tree.nodes.size()); ++i) {
    SCOPED_TRACE(i);
    const SnapshotNode& node = tree.nodes[i];
    const Snapshot& s = node.snapshot;
    if (i >= leaves) {
      ASSERT_FALSE(node.is_leaf());
      const auto [left, right] = node.children;
      ASSERT_GE(left, 0);
      ASSERT_LT(left, i);
      ASSERT_LT(right, i);
      const FrameRange a = tree.nodes[left].snapshot.range, b = tree.nodes[right].snapshot.range;
      // Exactly its children's ranges side by side.
      EXPECT_EQ(a.last + 1, b.first);
      EXPECT_EQ(s.range, (FrameRange{a.first, b.last}));
      EXPECT_EQ(tree.nodes[left].parent, i);
      EXPECT_EQ(tree.nodes[right].parent, i);
      ++parents_seen[left];
      ++parents_seen[right];
      // Its combining complexity (Eq. 9) from its terms: C'plane and C'pose in
      // [0, 1], C'length the merged duration's (unbounded).
      ASSERT_TRUE(node.complexity.has_value());
      for (double term : {node.plane_term, node.pose_term}) {
        EXPECT_GE(term, 0.0);
        EXPECT_LE(term, 1.0);
      }
      EXPECT_EQ(node.length_term, length_term(a, b, tree.frame_time));
      EXPECT_GT(node.length_term, 0.0);
      EXPECT_NEAR(*node.complexity,
                  kPlaneWeight * node.plane_term + kPoseWeight * node.pose_term +
                      kLengthWeight * node.length_term,
                  1e-12);
    }
    // At least one key frame, all inside its range, all from the pool.
    ASSERT_FALSE(s.key_frames.empty());
    EXPECT_TRUE(std::is_sorted(s.key_frames.begin(), s.key_frames.end()));
    for (int k : s.key_frames) {
      EXPECT_TRUE(s.range.contains(k)) << k;
      EXPECT_TRUE(std::binary_search(pool.begin(), pool.end(), k)) << k;
    }
    // A unit view within 90° of the root's.
    EXPECT_NEAR(s.view_direction.norm(), 1.0, 1e-12);
    EXPECT_GE(s.view_direction.dot(root.snapshot.view_direction), -1e-9);
    for (int j : s.trajectory_joints)
      EXPECT_EQ(std::count(body.points.begin(), body.points.end(), j), 1) << j;
    EXPECT_GT(node.aspect, 0.0);
    EXPECT_TRUE(std::isfinite(node.aspect));
  }
  for (int i = 0; i + 1 < static_cast<int>(tree.nodes.size()); ++i) EXPECT_EQ(parents_seen[i], 1);
}

TEST(SnapshotTree, InvariantsHoldOnEveryRealMotion) {
  DYNCOMIC_REQUIRE_SHARED_DATA();
  const auto files = ::dyncomic::testing::shared_bvh_files();
  EXPECT_GE(files.size(), 184u);  // cmu-131 3, cmu-cc 5, bandai-1 174, zup 2
  for (const auto& path : files) {
    SCOPED_TRACE(path.string());
    const Poses poses = testing::load_poses(path);
    check_invariants(build_snapshot_tree(poses, analyze_body(poses)), poses);
    if (::testing::Test::HasFatalFailure()) return;
  }
}

TEST(SnapshotTree, SameInputSameTree) {
  DYNCOMIC_REQUIRE_SHARED_DATA();
  for (const char* name : {"cmu-131/131_03.bvh", "cmu-cc/006_10.bvh",
                           "bandai-1/data/dataset-1_dance-short_normal_001.bvh"}) {
    SCOPED_TRACE(name);
    const Poses poses = testing::load_poses(::dyncomic::testing::shared_data_dir() / name);
    EXPECT_EQ(snapshot_tree_json(build_snapshot_tree(poses, analyze_body(poses)), poses),
              snapshot_tree_json(build_snapshot_tree(poses, analyze_body(poses)), poses));
  }
}

TEST(SnapshotTree, SingleFrameAndStillMotionsAreOneLeaf) {
  for (int frames : {1, 120}) {
    SCOPED_TRACE(frames);
    Poses poses = testing::blank_poses(testing::figure_names(), testing::figure_parents(), frames);
    for (int f = 0; f < frames; ++f)
      testing::set_figure(poses, f, Eigen::Vector3d(0, 0.95, 0), 0.4);
    const SnapshotTree tree = build_snapshot_tree(poses, analyze_body(poses));
    check_invariants(tree, poses);
    EXPECT_EQ(tree.nodes.size(), 1u);
    EXPECT_EQ(tree.nodes[0].snapshot.key_frames, (std::vector<int>{frames - 1}));
  }
}

/* Four strokes at 60 fps: two arm swings (out, back), then two knee lifts
   (up, down) with the arms still. Strokes of one kind are alike, so they
   combine first (§5.2: "combining similar motion earlier"):

              6
            /   \
           4     5
          / \   / \
         0   1 2   3
        arm arm knee knee                                                  */
TEST(SnapshotTree, SimilarStrokesCombineFirst) {
  const std::vector<int> turns{0, 40, 80, 120, 160};
  Poses poses = testing::blank_poses(testing::figure_names(), testing::figure_parents(), 161);
  for (int k = 0; k < 4; ++k) {
    for (int f = turns[k]; f <= turns[k + 1]; ++f) {
      const double t = double(f - turns[k]) / (turns[k + 1] - turns[k]);
      const double ease = 0.5 - 0.5 * std::cos(std::numbers::pi * t);
      const double phase = k % 2 == 0 ? ease : 1.0 - ease;
      const bool arms = k < 2;
      testing::set_figure(poses, f, Eigen::Vector3d(0, 0.95, 0), arms ? 0.2 + 1.4 * phase : 0.2,
                          arms ? 0.0 : 1.2 * phase);
    }
  }
  const SnapshotTree tree = build_snapshot_tree(poses, analyze_body(poses));
  check_invariants(tree, poses);
  ASSERT_EQ(tree.leaf_count(), 4);
  EXPECT_EQ(tree.nodes[6].children, (std::array<int, 2>{4, 5}));
  const std::array<int, 2> arms{0, 1}, knees{2, 3};
  EXPECT_TRUE((tree.nodes[4].children == arms && tree.nodes[5].children == knees) ||
              (tree.nodes[4].children == knees && tree.nodes[5].children == arms));
  EXPECT_GT(*tree.nodes[6].complexity,
            std::max(*tree.nodes[4].complexity, *tree.nodes[5].complexity));
}

TEST(SnapshotTree, AWalkAndWhatFollowsItAreTheRootsChildren) {
  // The procedural figure walks for 6 s, then stands, waves and hops for 5 s:
  // the walk's steps combine with each other before anything combines with
  // the action, so the root splits where the walk ends (frame 360 at 60 fps).
  examples::ProceduralMotionSpec spec;
  spec.walk_seconds = 6;
  spec.action_seconds = 5;
  const Poses poses = testing::load_poses_from_text(examples::procedural_bvh(spec));
  const SnapshotTree tree = build_snapshot_tree(poses, analyze_body(poses));
  check_invariants(tree, poses);
  const SnapshotNode& root = tree.nodes[tree.root];
  EXPECT_NEAR(tree.nodes[root.children[0]].snapshot.range.last, 360, 6);
}

double elevation(const Eigen::Vector3d& v) { return std::asin(v.y()) / kDegree; }

TEST(SnapshotTree, RootSeesAStraightWalkFromTheSide) {
  DYNCOMIC_REQUIRE_SHARED_DATA();
  // Every straight walk and run of the data: bandai-1's 30 walks and 15 runs,
  // cmu-cc's walk and run. The root looks at the walker within 15° of square
  // to its travel (the hips' displacement) and near the horizon.
  std::vector<std::filesystem::path> walks;
  for (const auto& path : ::dyncomic::testing::shared_bvh_files("bandai-1")) {
    const std::string name = path.filename().string();
    if (name.find("_walk_") != std::string::npos || name.find("_run_") != std::string::npos)
      walks.push_back(path);
  }
  walks.push_back(::dyncomic::testing::shared_data_dir() / "cmu-cc/002_01.bvh");
  walks.push_back(::dyncomic::testing::shared_data_dir() / "cmu-cc/002_03.bvh");
  ASSERT_EQ(walks.size(), 47u);
  for (const auto& path : walks) {
    SCOPED_TRACE(path.filename().string());
    const Poses poses = testing::load_poses(path);
    const SnapshotTree tree = build_snapshot_tree(poses, analyze_body(poses));
    const Eigen::Vector3d view = tree.nodes[tree.root].snapshot.view_direction;
    const int hips = make_body_model(poses).points.front();
    Eigen::Vector3d travel = poses.at(poses.frame_count - 1, hips) - poses.at(0, hips);
    travel.y() = 0;
    ASSERT_GT(travel.norm(), 0.5 * poses.body_height);
    EXPECT_LE(std::abs(view.dot(travel.normalized())), std::sin(15 * kDegree));
    EXPECT_LE(elevation(view), 20.0);
  }
}

TEST(SnapshotTree, RootSeesACircleOrSpiralWalkFromAbove) {
  for (examples::WalkPath path : {examples::WalkPath::kCircle, examples::WalkPath::kSpiral}) {
    for (double seconds : {6.0, 12.0}) {
      SCOPED_TRACE(static_cast<int>(path) * 100 + seconds);
      const Poses poses = testing::procedural_walk(path, seconds);
      const SnapshotTree tree = build_snapshot_tree(poses, analyze_body(poses));
      check_invariants(tree, poses);
      EXPECT_GT(elevation(tree.nodes[tree.root].snapshot.view_direction), 45.0);
    }
  }
  // … and a straight one from the side.
  const Poses straight = testing::procedural_walk(examples::WalkPath::kStraight, 8.0);
  const SnapshotTree tree = build_snapshot_tree(straight, analyze_body(straight));
  EXPECT_LE(elevation(tree.nodes[tree.root].snapshot.view_direction), 20.0);
}

TEST(SnapshotTree, ExactAndSampledPoseComplexityGiveTheSameTreeOnShortMotions) {
  DYNCOMIC_REQUIRE_SHARED_DATA();
  // Durations of at most kPoseQueryFrames (128) frames are compared exactly either
  // way; the measured differences on longer ones are in docs/method.md.
  const Poses poses = testing::load_poses(::dyncomic::testing::shared_data_dir() /
                                          "bandai-1/data/dataset-1_kick_normal_001.bvh");
  const SnapshotTree sampled = build_snapshot_tree(poses, analyze_body(poses));
  const SnapshotTree exact =
      build_snapshot_tree(poses, analyze_body(poses), TreeOptions{PoseComplexityMethod::kExact});
  ASSERT_EQ(sampled.nodes.size(), exact.nodes.size());
  for (std::size_t i = 0; i < exact.nodes.size(); ++i) {
    EXPECT_EQ(sampled.nodes[i].snapshot.range, exact.nodes[i].snapshot.range);
    EXPECT_EQ(sampled.nodes[i].children, exact.nodes[i].children);
  }
}

// The tree is built with the body analysis the caller keeps for drawing:
// one of other poses is refused, not silently used.
TEST(SnapshotTree, ABodyAnalysisOfOtherPosesIsARequestError) {
  const Poses walk = testing::procedural_walk(examples::WalkPath::kStraight, 2.0);
  const Poses longer = testing::procedural_walk(examples::WalkPath::kStraight, 3.0);
  try {
    build_snapshot_tree(walk, analyze_body(longer));
    ADD_FAILURE() << "no error";
  } catch (const RequestError& e) {
    EXPECT_EQ(e.field(), "body");
  }
}

TEST(TreeDepth, CountsMergesOnTheLongestPath) {
  SnapshotTree tree;
  tree.nodes.resize(1);
  tree.root = 0;
  EXPECT_EQ(tree_depth(tree), 0);
  /*        4
           / \
          3   2
         / \
        0   1     */
  tree.nodes.resize(5);
  tree.nodes[3].children = {0, 1};
  tree.nodes[4].children = {3, 2};
  tree.root = 4;
  EXPECT_EQ(tree_depth(tree), 2);
}

}  // namespace
}  // namespace dyncomic
