#include "synthetic_tree.h"

#include <algorithm>
#include <cassert>
#include <string>

namespace dyncomic::testing {
namespace {

int add_parent(SnapshotTree& tree, int left, int right, double complexity, double aspect) {
  SnapshotNode parent;
  parent.children = {left, right};
  parent.snapshot.range = {tree.nodes[left].snapshot.range.first,
                           tree.nodes[right].snapshot.range.last};
  parent.complexity = complexity;
  parent.aspect = aspect;
  const int index = static_cast<int>(tree.nodes.size());
  tree.nodes[left].parent = index;
  tree.nodes[right].parent = index;
  tree.nodes.push_back(parent);
  return index;
}

SnapshotTree leaves_only(const std::vector<int>& frames, const std::vector<double>& aspects) {
  SnapshotTree tree;
  tree.frame_time = 1.0 / 120;
  int first = 0;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    SnapshotNode leaf;
    leaf.snapshot.range = {first, first + frames[i] - 1};
    leaf.aspect = aspects[i];
    tree.key_frame_pool.push_back(first);
    first += frames[i];
    tree.nodes.push_back(leaf);
  }
  tree.frame_count = first;
  return tree;
}

}  // namespace

SnapshotTree random_tree(std::mt19937& rng, const SyntheticTreeOptions& options) {
  std::uniform_int_distribution<int> frames(options.min_leaf_frames, options.max_leaf_frames);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<int> leaf_frames;
  std::vector<double> leaf_aspects;
  for (int i = 0; i < options.leaves; ++i) {
    leaf_frames.push_back(frames(rng));
    leaf_aspects.push_back(0.3 + 2.2 * unit(rng));
  }
  SnapshotTree tree = leaves_only(leaf_frames, leaf_aspects);
  std::vector<int> row(options.leaves);
  for (int i = 0; i < options.leaves; ++i) row[i] = i;
  while (row.size() > 1) {
    std::uniform_int_distribution<int> position(0, static_cast<int>(row.size()) - 2);
    const int p = position(rng);
    const SnapshotNode& left = tree.nodes[row[p]];
    const SnapshotNode& right = tree.nodes[row[p + 1]];
    double complexity = unit(rng);
    if (options.complexity_grows_upwards)
      complexity =
          std::max(left.complexity.value_or(0), right.complexity.value_or(0)) + 0.3 * unit(rng);
    double aspect = (left.aspect + right.aspect) * (0.5 + 0.5 * unit(rng));
    if (unit(rng) < options.wide_chance) aspect = 20 + 40 * unit(rng);
    const int parent = add_parent(tree, row[p], row[p + 1], complexity, aspect);
    row.erase(row.begin() + p + 1);
    row[p] = parent;
  }
  tree.root = row[0];
  return tree;
}

SnapshotTree tree_from_merges(const std::vector<int>& leaf_frames,
                              const std::vector<double>& leaf_aspects,
                              const std::vector<Merge>& merges) {
  assert(leaf_frames.size() == leaf_aspects.size());
  assert(merges.size() + 1 == leaf_frames.size());
  SnapshotTree tree = leaves_only(leaf_frames, leaf_aspects);
  std::vector<int> row(leaf_frames.size());
  for (std::size_t i = 0; i < row.size(); ++i) row[i] = static_cast<int>(i);
  for (const Merge& merge : merges) {
    const int parent = add_parent(tree, row[merge.position], row[merge.position + 1],
                                  merge.complexity, merge.aspect);
    row.erase(row.begin() + merge.position + 1);
    row[merge.position] = parent;
  }
  tree.root = row[0];
  return tree;
}

bool tiles_all_frames(const SnapshotTree& tree, const Cut& cut, std::string* why) {
  int next = 0;
  for (const int node : cut.nodes) {
    if (node < 0 || node >= static_cast<int>(tree.nodes.size())) {
      if (why) *why = "node " + std::to_string(node) + " is no node of the tree";
      return false;
    }
    const FrameRange range = tree.nodes[node].snapshot.range;
    if (range.first != next) {
      if (why)
        *why = "node " + std::to_string(node) + " starts at frame " + std::to_string(range.first) +
               ", expected " + std::to_string(next);
      return false;
    }
    next = range.last + 1;
  }
  if (next != tree.frame_count) {
    if (why)
      *why = "the cut ends at frame " + std::to_string(next - 1) + " of " +
             std::to_string(tree.frame_count);
    return false;
  }
  return true;
}

SnapshotTree walk_tree() {
  return tree_from_merges(std::vector<int>(8, 100), std::vector<double>(8, 1.0),
                          {{0, 0.1, 1.8},
                           {1, 0.1, 1.8},
                           {2, 0.1, 1.8},
                           {3, 0.1, 1.8},
                           {0, 0.2, 3.0},
                           {1, 0.2, 3.0},
                           {0, 0.3, 4.0}});
}

std::vector<Cut> neighbours(const SnapshotTree& tree, const Cut& cut) {
  std::vector<Cut> result;
  for (int i = 0; i < cut.panel_count(); ++i) {
    const SnapshotNode& node = tree.nodes[cut.nodes[i]];
    if (!node.is_leaf()) {
      Cut expanded = cut;
      expanded.nodes[i] = node.children[1];
      expanded.nodes.insert(expanded.nodes.begin() + i, node.children[0]);
      result.push_back(expanded);
    }
    if (i + 1 < cut.panel_count()) {
      const int parent = tree.nodes[cut.nodes[i]].parent;
      if (parent >= 0 && tree.nodes[parent].children[0] == cut.nodes[i] &&
          tree.nodes[parent].children[1] == cut.nodes[i + 1]) {
        Cut collapsed = cut;
        collapsed.nodes[i] = parent;
        collapsed.nodes.erase(collapsed.nodes.begin() + i + 1);
        result.push_back(collapsed);
      }
    }
  }
  return result;
}

}  // namespace dyncomic::testing
