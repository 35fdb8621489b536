// Snapshot trees made up for tests: random binary trees with complexities and
// aspects, built the way tree/ builds real ones (leaves first in time order,
// then internal nodes in merge order, a child's index below its parent's).
#pragma once

#include <random>
#include <string>
#include <vector>

#include "dyncomic/compose/cut.h"
#include "dyncomic/tree/snapshot_tree.h"

namespace dyncomic::testing {

struct SyntheticTreeOptions {
  int leaves = 10;
  // true: every parent is at least as complex as its children (as merging the
  // least complex pair first tends to give); false: complexities at random.
  bool complexity_grows_upwards = true;
  // Chance that an internal node's picture is very wide (a long walk from the
  // side, aspect 20 to 60).
  double wide_chance = 0.1;
  int min_leaf_frames = 10, max_leaf_frames = 200;
};

// A random tree; the same generator state gives the same tree.
SnapshotTree random_tree(std::mt19937& rng, const SyntheticTreeOptions& options);

// A tree from leaf frame counts and aspects, merged in the given order: each
// merge joins the adjacent nodes at positions (p, p + 1) of the current row of
// nodes, with the given complexity and aspect. For hand-drawn test trees.
struct Merge {
  int position;
  double complexity;
  double aspect;
};
SnapshotTree tree_from_merges(const std::vector<int>& leaf_frames,
                              const std::vector<double>& leaf_aspects,
                              const std::vector<Merge>& merges);

// Eight leaves of 100 frames, each as wide as high; pairs 1.8, halves 3 and
// the whole 4 times as wide as high (a walk seen from the side grows wider
// with its duration):
//
//                          14 (4.0)
//                 .-----------'-----------.
//              12 (3.0)                13 (3.0)
//           .-----'-----.           .-----'-----.
//         8 (1.8)     9 (1.8)    10 (1.8)    11 (1.8)
//        .--'--.     .--'--.     .--'--.     .--'--.
//        0     1     2     3     4     5     6     7
SnapshotTree walk_tree();

// Every comic one collapse or one expansion away from `cut` (the paper's
// one-step moves, §6.1–6.2).
std::vector<Cut> neighbours(const SnapshotTree& tree, const Cut& cut);

// True when the cut's nodes tile frames [0, tree.frame_count) in order; else
// a gtest failure message in `why`.
bool tiles_all_frames(const SnapshotTree& tree, const Cut& cut, std::string* why = nullptr);

}  // namespace dyncomic::testing
