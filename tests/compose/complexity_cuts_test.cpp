#include "dyncomic/compose/complexity_cuts.h"

#include <algorithm>
#include <random>
#include <set>

#include <gtest/gtest.h>

#include "dyncomic/common/error.h"

#include "synthetic_tree.h"

namespace dyncomic {
namespace {

using testing::Merge;
using testing::random_tree;
using testing::tiles_all_frames;
using testing::tree_from_merges;

// Frames 0–9 | 10–19 | 20–29 | 30–39 in leaves 0–3:
//
//                 6 (C = 0.9)
//            .-------'-------.
//       4 (C = 0.2)     5 (C = 0.6)
//        .--'--.         .--'--.
//        0     1         2     3
SnapshotTree growing_tree() {
  return tree_from_merges({10, 10, 10, 10}, {1, 1, 1, 1}, {{0, 0.2, 2}, {1, 0.6, 2}, {0, 0.9, 4}});
}

// The same shape with the root less complex than its children:
//
//                 6 (C = 0.3)
//            .-------'-------.
//       4 (C = 0.8)     5 (C = 0.5)
//        .--'--.         .--'--.
//        0     1         2     3
SnapshotTree inverted_tree() {
  return tree_from_merges({10, 10, 10, 10}, {1, 1, 1, 1}, {{0, 0.8, 2}, {1, 0.5, 2}, {0, 0.3, 4}});
}

TEST(ComplexityCuts, SequenceOfHandDrawnTreeExpandsMostComplexFirst) {
  const SnapshotTree tree = growing_tree();
  EXPECT_EQ(expansion_order(tree), (std::vector<int>{6, 5, 4}));
  const std::vector<Cut> sequence = cut_sequence(tree);
  ASSERT_EQ(sequence.size(), 4u);
  EXPECT_EQ(sequence[0].nodes, (std::vector<int>{6}));
  EXPECT_EQ(sequence[1].nodes, (std::vector<int>{4, 5}));
  EXPECT_EQ(sequence[2].nodes, (std::vector<int>{4, 2, 3}));
  EXPECT_EQ(sequence[3].nodes, (std::vector<int>{0, 1, 2, 3}));
}

TEST(ComplexityCuts, ThresholdCollapsesNodesBelowIt) {
  const SnapshotTree tree = growing_tree();
  const struct {
    double threshold;
    std::vector<int> nodes;
  } cases[] = {{1.0, {6}},          {0.9, {4, 5}},       {0.7, {4, 5}},       {0.5, {4, 2, 3}},
               {0.2, {0, 1, 2, 3}}, {0.0, {0, 1, 2, 3}}, {-1.0, {0, 1, 2, 3}}};
  for (const auto& c : cases) {
    SCOPED_TRACE(c.threshold);
    EXPECT_EQ(cut_by_threshold(tree, c.threshold).nodes, c.nodes);
  }
}

TEST(ComplexityCuts, CollapsedParentHidesMoreComplexChildren) {
  // A node below the threshold is shown whole, whatever lies under it (§6:
  // a collapsed node is "detached with all its children").
  const SnapshotTree tree = inverted_tree();
  EXPECT_EQ(cut_by_threshold(tree, 0.4).nodes, (std::vector<int>{6}));
  EXPECT_EQ(cut_by_threshold(tree, 0.25).nodes, (std::vector<int>{0, 1, 2, 3}));
  // The lengthening rule can only reach 4 and 5 through 6; then 4 (0.8) before 5 (0.5).
  EXPECT_EQ(expansion_order(tree), (std::vector<int>{6, 4, 5}));
}

TEST(ComplexityCuts, OneLeafTreeHasOneComic) {
  const SnapshotTree tree = tree_from_merges({25}, {1.5}, {});
  EXPECT_TRUE(expansion_order(tree).empty());
  EXPECT_EQ(cut_sequence(tree), (std::vector<Cut>{Cut{{0}}}));
  EXPECT_EQ(cut_with_panels(tree, 1).nodes, (std::vector<int>{0}));
  EXPECT_EQ(cut_by_threshold(tree, 0.5).nodes, (std::vector<int>{0}));
  EXPECT_THROW(cut_with_panels(tree, 2), RequestError);
  EXPECT_THROW(cut_with_panels(tree, 0), RequestError);
}

// The node `next` expands in `cut` (next = cut with one node replaced by its
// children); -1 when next is no such step.
int expanded_node(const SnapshotTree& tree, const Cut& cut, const Cut& next) {
  if (next.panel_count() != cut.panel_count() + 1) return -1;
  for (int i = 0; i < cut.panel_count(); ++i) {
    if (cut.nodes[i] == next.nodes[i]) continue;
    const SnapshotNode& node = tree.nodes[cut.nodes[i]];
    if (node.is_leaf() || next.nodes[i] != node.children[0] ||
        next.nodes[i + 1] != node.children[1])
      return -1;
    if (!std::equal(cut.nodes.begin() + i + 1, cut.nodes.end(), next.nodes.begin() + i + 2))
      return -1;
    return cut.nodes[i];
  }
  return -1;
}

void check_sequence(const SnapshotTree& tree, bool complexity_grows_upwards) {
  const std::vector<Cut> sequence = cut_sequence(tree);
  ASSERT_EQ(static_cast<int>(sequence.size()), tree.leaf_count());
  for (int k = 1; k <= tree.leaf_count(); ++k) {
    SCOPED_TRACE("panels " + std::to_string(k));
    const Cut& cut = sequence[k - 1];
    EXPECT_EQ(cut.panel_count(), k);
    std::string why;
    EXPECT_TRUE(tiles_all_frames(tree, cut, &why)) << why;
    EXPECT_EQ(cut_with_panels(tree, k), cut);
    if (k == tree.leaf_count()) break;
    const Cut& next = sequence[k];
    const int expanded = expanded_node(tree, cut, next);
    ASSERT_GE(expanded, 0) << "comic " << k + 1 << " is no single expansion of comic " << k;
    // Lengthening expands the displayed node of greatest complexity.
    for (const int shown : cut.nodes) {
      if (!tree.nodes[shown].is_leaf()) {
        EXPECT_LE(*tree.nodes[shown].complexity, *tree.nodes[expanded].complexity);
      }
    }
    // Shortening collapses the collapsible node of least complexity: the
    // internal nodes whose both children `next` shows.
    if (complexity_grows_upwards) {
      const std::set<int> shown(next.nodes.begin(), next.nodes.end());
      for (std::size_t i = 0; i < tree.nodes.size(); ++i) {
        const SnapshotNode& node = tree.nodes[i];
        if (!node.is_leaf() && shown.count(node.children[0]) && shown.count(node.children[1])) {
          EXPECT_GE(*node.complexity, *tree.nodes[expanded].complexity);
        }
      }
    }
  }
}

TEST(ComplexityCuts, SequenceStepsByTheRulesOfSection61) {
  std::mt19937 rng(61);
  for (const bool grows : {true, false}) {
    for (int trial = 0; trial < 150; ++trial) {
      const int leaves = 1 + trial % 40;
      SCOPED_TRACE("grows " + std::to_string(grows) + ", trial " + std::to_string(trial));
      const SnapshotTree tree =
          random_tree(rng, {.leaves = leaves, .complexity_grows_upwards = grows});
      check_sequence(tree, grows);
      if (::testing::Test::HasFailure()) return;
    }
  }
}

TEST(ComplexityCuts, EveryThresholdCutIsInTheSequence) {
  std::mt19937 rng(62);
  std::uniform_real_distribution<double> threshold(-0.1, 1.5);
  for (const bool grows : {true, false}) {
    for (int trial = 0; trial < 100; ++trial) {
      SCOPED_TRACE("grows " + std::to_string(grows) + ", trial " + std::to_string(trial));
      const SnapshotTree tree =
          random_tree(rng, {.leaves = 1 + trial % 50, .complexity_grows_upwards = grows});
      for (int t = 0; t < 10; ++t) {
        const double value = threshold(rng);
        const Cut cut = cut_by_threshold(tree, value);
        std::string why;
        ASSERT_TRUE(tiles_all_frames(tree, cut, &why)) << why;
        EXPECT_EQ(cut_with_panels(tree, cut.panel_count()), cut) << "threshold " << value;
        // Every shown internal node is below the threshold, every hidden
        // ancestor at or above it.
        for (const int node : cut.nodes) {
          if (!tree.nodes[node].is_leaf()) {
            EXPECT_LT(*tree.nodes[node].complexity, value);
          }
          for (int up = tree.nodes[node].parent; up >= 0; up = tree.nodes[up].parent) {
            EXPECT_GE(*tree.nodes[up].complexity, value);
          }
        }
      }
    }
  }
}

TEST(ComplexityCuts, DeepPathTreeDoesNotOverflowTheStack) {
  // A motion whose merges always join the last node: a path 20,000 levels deep.
  const int leaves = 20000;
  std::vector<Merge> merges;
  for (int i = 0; i < leaves - 1; ++i) merges.push_back({0, 1.0 + i, 1.0});
  const SnapshotTree tree =
      tree_from_merges(std::vector<int>(leaves, 3), std::vector<double>(leaves, 1.0), merges);
  const Cut all = cut_with_panels(tree, leaves);
  EXPECT_TRUE(tiles_all_frames(tree, all));
  EXPECT_EQ(cut_by_threshold(tree, 0.0).panel_count(), leaves);
}

}  // namespace
}  // namespace dyncomic
