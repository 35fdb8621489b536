#include "dyncomic/tree/tree_builder.h"

#include <array>
#include <cassert>
#include <cmath>
#include <limits>
#include <queue>
#include <vector>

#include "dyncomic/common/error.h"
#include "dyncomic/common/worker_pool.h"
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
  const int threads = resolve_thread_count(options.threads, "threads");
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
  // Every node's slot exists before any thread writes one.
  tree.nodes.resize(static_cast<std::size_t>(node_count));
  auto make_node = [&](int index, FrameRange range) {
    SnapshotNode& node = tree.nodes[index];
    node.snapshot = make_snapshot(poses, range, context);
    node.aspect = scene_aspect(poses, body, node.snapshot);
  };
  WorkerPool pool(threads);
  pool.run(leaf_count, [&](int i) { make_node(i, leaves[i]); });

  // C_pose (Eq. 4) in halves, so that two threads share one candidate:
  // half 0 is the sum from `a` to `b`, half 1 from `b` to `a`, and
  // pose_complexity adds them in that order. The exact method computes both
  // in one pass, as half 0.
  const bool sampled = options.pose_complexity == PoseComplexityMethod::kSampled;
  auto pose_half = [&](FrameRange a, FrameRange b, int half) {
    if (sampled)
      return half == 0 ? directed_pose_complexity(clouds, a, b)
                       : directed_pose_complexity(clouds, b, a);
    return half == 0 ? pose_complexity(clouds, a, b, options.pose_complexity) : 0.0;
  };
  auto range_of = [&](int index) { return tree.nodes[index].snapshot.range; };

  std::priority_queue<Candidate, std::vector<Candidate>, LaterOrMoreComplex> queue;
  auto consider = [&](int left, int right, double raw_pose) {
    const Snapshot& a = tree.nodes[left].snapshot;
    const Snapshot& b = tree.nodes[right].snapshot;
    queue.push({combine_terms(a.view_direction, a.range, b.view_direction, b.range, raw_pose,
                              poses.frame_time),
                a.range.first, left, right});
  };
  {
    std::vector<double> halves(static_cast<std::size_t>(2 * std::max(leaf_count - 1, 0)));
    pool.run(static_cast<int>(halves.size()),
             [&](int t) { halves[t] = pose_half(leaves[t / 2], leaves[t / 2 + 1], t % 2); });
    for (int i = 0; i + 1 < leaf_count; ++i) consider(i, i + 1, halves[2 * i] + halves[2 * i + 1]);
  }

  // The live nodes, left to right, as a doubly linked list over node indices.
  std::vector<int> prev(static_cast<std::size_t>(node_count), -1);
  std::vector<int> next(static_cast<std::size_t>(node_count), -1);
  std::vector<std::uint8_t> live(static_cast<std::size_t>(node_count), 0);
  for (int i = 0; i < leaf_count; ++i) {
    prev[i] = i - 1;
    next[i] = i + 1 < leaf_count ? i + 1 : -1;
    live[i] = 1;
  }

  int merged = leaf_count;  // the next node's index
  while (!queue.empty()) {
    const Candidate best = queue.top();
    queue.pop();
    // Stale: one side has merged since (its neighbour changed).
    if (!live[best.left] || !live[best.right] || next[best.left] != best.right) continue;

    const int node_index = merged++;
    const FrameRange range{range_of(best.left).first, range_of(best.right).last};
    const int before = prev[best.left], after = next[best.right];
    // The merged node's snapshot and the C_pose halves of its candidates
    // with its neighbours (before, node) and (node, after): independent.
    std::array<double, 4> halves{};
    pool.run(5, [&](int t) {
      if (t == 0) return make_node(node_index, range);
      const int half = (t - 1) % 2;
      if (t <= 2 && before >= 0) halves[t - 1] = pose_half(range_of(before), range, half);
      if (t >= 3 && after >= 0) halves[t - 1] = pose_half(range, range_of(after), half);
    });

    SnapshotNode& node = tree.nodes[node_index];
    node.children = {best.left, best.right};
    node.complexity = best.complexity.total;
    node.plane_term = best.complexity.plane;
    node.pose_term = best.complexity.pose;
    node.length_term = best.complexity.length;
    node.raw_pose_complexity = best.complexity.raw_pose;
    tree.nodes[best.left].parent = tree.nodes[best.right].parent = node_index;

    live[best.left] = live[best.right] = 0;
    live[node_index] = 1;
    prev[node_index] = before;
    next[node_index] = after;
    if (before >= 0) next[before] = node_index;
    if (after >= 0) prev[after] = node_index;
    if (before >= 0) consider(before, node_index, halves[0] + halves[1]);
    if (after >= 0) consider(node_index, after, halves[2] + halves[3]);
  }
  assert(merged == node_count);
  tree.root = static_cast<int>(tree.nodes.size()) - 1;
  assert(static_cast<int>(tree.nodes.size()) == node_count);
  return tree;
}

}  // namespace dyncomic
