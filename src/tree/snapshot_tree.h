// The snapshot tree (§5): a binary hierarchy of snapshots built bottom-up.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "dyncomic/snapshot/snapshot.h"

namespace dyncomic {

struct SnapshotNode {
  Snapshot snapshot;
  std::array<int, 2> children{-1, -1};  // left (earlier frames) first; -1,-1 for a leaf
  int parent = -1;                      // -1 for the root
  // Combining complexity C of Eq. 9 for internal nodes (the cost of merging
  // its two children); nullopt for leaves.
  std::optional<double> complexity;
  // Its terms, kept for calibration: C'plane and C'pose in [0, 1], C'length ≥ 0
  // (combining_complexity.h).
  double plane_term = 0, pose_term = 0, length_term = 0;
  double raw_pose_complexity = 0;  // C_pose of Eq. 4 (pose distance units), before Eq. 7
  double aspect = 1;               // natural panel width / height of its picture

  bool is_leaf() const { return children[0] < 0; }
};

// Nodes in one array; leaves first in time order, then internal nodes in the
// order they were merged, so a child's index is always less than its parent's.
struct SnapshotTree {
  std::vector<SnapshotNode> nodes;
  int root = -1;
  int frame_count = 0;
  double frame_time = 0;
  std::vector<int> key_frame_pool;  // ascending: frame 0 and the last frame of every leaf

  int leaf_count() const { return (static_cast<int>(nodes.size()) + 1) / 2; }
};

}  // namespace dyncomic
