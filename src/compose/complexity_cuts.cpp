#include "dyncomic/compose/complexity_cuts.h"

#include <cassert>
#include <queue>
#include <string>
#include <utility>

#include "dyncomic/common/error.h"

namespace dyncomic {
namespace {

// The complexity the §6.1 rules rank an internal node by. Every internal node
// of a built tree has one; a missing value ranks as least complex.
double complexity_of(const SnapshotNode& node) { return node.complexity.value_or(0.0); }

// Appends the displayed nodes under `start` to `cut`, depth first (§5.3):
// a node marked in `expanded` shows its children instead of itself.
void collect_displayed(const SnapshotTree& tree, const std::vector<char>& expanded, int start,
                       Cut& cut) {
  // An explicit stack: a degenerate (path-like) tree of a long motion can be
  // thousands of levels deep.
  std::vector<int> stack{start};
  while (!stack.empty()) {
    const int index = stack.back();
    stack.pop_back();
    const SnapshotNode& node = tree.nodes[index];
    if (!node.is_leaf() && expanded[index]) {
      stack.push_back(node.children[1]);  // right below left: left comes out first
      stack.push_back(node.children[0]);
    } else {
      cut.nodes.push_back(index);
    }
  }
}

}  // namespace

Cut cut_by_threshold(const SnapshotTree& tree, double threshold) {
  assert(tree.root >= 0);
  std::vector<char> expanded(tree.nodes.size(), 0);
  for (std::size_t i = 0; i < tree.nodes.size(); ++i) {
    const SnapshotNode& node = tree.nodes[i];
    expanded[i] = !node.is_leaf() && complexity_of(node) >= threshold;
  }
  Cut cut;
  collect_displayed(tree, expanded, tree.root, cut);
  return cut;
}

std::vector<int> expansion_order(const SnapshotTree& tree) {
  assert(tree.root >= 0);
  // A max-heap of the displayed internal nodes (the frontier). Popping the
  // greatest is the lengthening rule of §6.1; its children join the frontier.
  struct Ranked {
    double complexity;
    int first_frame;
    int node;
  };
  const auto less_urgent = [](const Ranked& a, const Ranked& b) {
    if (a.complexity != b.complexity) return a.complexity < b.complexity;
    if (a.first_frame != b.first_frame) return a.first_frame > b.first_frame;
    return a.node > b.node;
  };
  std::priority_queue<Ranked, std::vector<Ranked>, decltype(less_urgent)> frontier(less_urgent);
  const auto offer = [&](int index) {
    const SnapshotNode& node = tree.nodes[index];
    if (!node.is_leaf()) frontier.push({complexity_of(node), node.snapshot.range.first, index});
  };
  std::vector<int> order;
  order.reserve(tree.nodes.size() / 2);
  offer(tree.root);
  while (!frontier.empty()) {
    const int index = frontier.top().node;
    frontier.pop();
    order.push_back(index);
    offer(tree.nodes[index].children[0]);
    offer(tree.nodes[index].children[1]);
  }
  return order;
}

Cut cut_after_expansions(const SnapshotTree& tree, std::span<const int> order, int expansions) {
  assert(0 <= expansions && expansions <= static_cast<int>(order.size()));
  std::vector<char> expanded(tree.nodes.size(), 0);
  for (int i = 0; i < expansions; ++i) expanded[order[i]] = 1;
  Cut cut;
  cut.nodes.reserve(static_cast<std::size_t>(expansions) + 1);
  collect_displayed(tree, expanded, tree.root, cut);
  return cut;
}

std::vector<Cut> cut_sequence(const SnapshotTree& tree) {
  const std::vector<int> order = expansion_order(tree);
  std::vector<Cut> sequence;
  sequence.reserve(order.size() + 1);
  // Each cut replaces the expanded node by its two children in the previous one.
  Cut cut{{tree.root}};
  sequence.push_back(cut);
  for (const int index : order) {
    Cut next;
    next.nodes.reserve(cut.nodes.size() + 1);
    for (const int shown : cut.nodes) {
      if (shown == index) {
        next.nodes.push_back(tree.nodes[index].children[0]);
        next.nodes.push_back(tree.nodes[index].children[1]);
      } else {
        next.nodes.push_back(shown);
      }
    }
    cut = std::move(next);
    sequence.push_back(cut);
  }
  return sequence;
}

Cut cut_with_panels(const SnapshotTree& tree, int panels) {
  const std::vector<int> order = expansion_order(tree);
  if (panels < 1 || panels > static_cast<int>(order.size()) + 1) {
    throw RequestError("panels", std::to_string(panels),
                       "the tree has " + std::to_string(order.size() + 1) + " leaves, so 1 to " +
                           std::to_string(order.size() + 1) + " panels");
  }
  return cut_after_expansions(tree, order, panels - 1);
}

}  // namespace dyncomic
