#include "dyncomic/tree/tree_builder.h"

#include <cassert>
#include <cmath>
#include <limits>
#include <queue>
#include <vector>

#include "dyncomic/common/error.h"
#include "dyncomic/motion/normalize.h"
#include "dyncomic/snapshot/segmentation.h"
#include "dyncomic/snapshot/snapshot_builder.h"

namespace dyncomic {
namespace {

// A pair of adjacent live nodes that could merge, with its complexity.
struct Candidate {
  CombiningComplexity complexity;
  int left_first = 0;  // first frame of the left node: the tie-break
  int left = -1, right = -1;
};

// Least complexity first; on exactly equal complexity the earlier pair, so
// the tree never depends on the order the queue happens to hold entries in.
struct LaterOrMoreComplex {
  bool operator()(const Candidate& a, const Candidate& b) const {
    if (a.complexity.total != b.complexity.total) return a.complexity.total > b.complexity.total;
    return a.left_first > b.left_first;
  }
};

}  // namespace

SnapshotTree build_snapshot_tree(const Poses& poses, const BodyAnalysis& analysis,
                                 const TreeOptions& options) {
  require_normalized(poses);
  if (analysis.clouds.size() != poses.frame_count ||
      analysis.clouds.point_count != analysis.body.point_count())
    throw RequestError("body", "the body analysis is not of these poses (analyze_body(poses))");
  SnapshotTree tree;
  tree.frame_count = poses.frame_count;
  tree.frame_time = poses.frame_time;

  const BodyModel& body = analysis.body;
  const PoseClouds& clouds = analysis.clouds;
  const std::vector<FrameRange> leaves = segment_monotonic(poses, body);

  // The key-frame pool (§4.2): the last frame of every leaf, and frame 0 so
  // that the first leaf may show where the motion starts.
  tree.key_frame_pool.push_back(0);
  for (const FrameRange& leaf : leaves)
    if (leaf.last != 0) tree.key_frame_pool.push_back(leaf.last);

  SnapshotContext context(analysis, tree.key_frame_pool);
  context.right_to_left = options.right_to_left;
  const EntireView entire = find_entire_view(poses, context);
  context.entire_view = entire.direction;
  context.top_view_up = entire.top_view_up;

  const int leaf_count = static_cast<int>(leaves.size());
  const int node_count = 2 * leaf_count - 1;
  tree.nodes.reserve(static_cast<std::size_t>(node_count));
  auto add_node = [&](FrameRange range) {
    SnapshotNode node;
    node.snapshot = make_snapshot(poses, range, context);
    node.aspect = scene_aspect(poses, body, node.snapshot);
    tree.nodes.push_back(std::move(node));
    return static_cast<int>(tree.nodes.size()) - 1;
  };
  for (const FrameRange& leaf : leaves) add_node(leaf);

  // The live nodes, left to right, as a doubly linked list over node indices.
  std::vector<int> prev(static_cast<std::size_t>(node_count), -1);
  std::vector<int> next(static_cast<std::size_t>(node_count), -1);
  std::vector<std::uint8_t> live(static_cast<std::size_t>(node_count), 0);
  for (int i = 0; i < leaf_count; ++i) {
    prev[i] = i - 1;
    next[i] = i + 1 < leaf_count ? i + 1 : -1;
    live[i] = 1;
  }

  std::priority_queue<Candidate, std::vector<Candidate>, LaterOrMoreComplex> queue;
  auto consider = [&](int left, int right) {
    if (left < 0 || right < 0) return;
    const Snapshot& a = tree.nodes[left].snapshot;
    const Snapshot& b = tree.nodes[right].snapshot;
    queue.push({combining_complexity(a.view_direction, a.range, b.view_direction, b.range, clouds,
                                     poses.frame_time, options.pose_complexity),
                a.range.first, left, right});
  };
  for (int i = 0; i + 1 < leaf_count; ++i) consider(i, i + 1);

  while (!queue.empty()) {
    const Candidate best = queue.top();
    queue.pop();
    // Stale: one side has merged since (its neighbour changed).
    if (!live[best.left] || !live[best.right] || next[best.left] != best.right) continue;

    const FrameRange range{tree.nodes[best.left].snapshot.range.first,
                           tree.nodes[best.right].snapshot.range.last};
    const int merged = add_node(range);
    SnapshotNode& node = tree.nodes[merged];
    node.children = {best.left, best.right};
    node.complexity = best.complexity.total;
    node.plane_term = best.complexity.plane;
    node.pose_term = best.complexity.pose;
    node.length_term = best.complexity.length;
    node.raw_pose_complexity = best.complexity.raw_pose;
    tree.nodes[best.left].parent = tree.nodes[best.right].parent = merged;

    live[best.left] = live[best.right] = 0;
    live[merged] = 1;
    prev[merged] = prev[best.left];
    next[merged] = next[best.right];
    if (prev[merged] >= 0) next[prev[merged]] = merged;
    if (next[merged] >= 0) prev[next[merged]] = merged;
    consider(prev[merged], merged);
    consider(merged, next[merged]);
  }
  tree.root = static_cast<int>(tree.nodes.size()) - 1;
  assert(static_cast<int>(tree.nodes.size()) == node_count);
  return tree;
}

}  // namespace dyncomic
