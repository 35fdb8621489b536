// Building the snapshot tree bottom-up by combining complexity (§5.2).
#pragma once

#include "dyncomic/motion/poses.h"
#include "dyncomic/snapshot/body_analysis.h"
#include "dyncomic/tree/combining_complexity.h"
#include "dyncomic/tree/snapshot_tree.h"

namespace dyncomic {

// How the tree is built: the sampled C_pose, or the exact one (for
// calibration and for measuring the sampled one).
struct TreeOptions {
  PoseComplexityMethod pose_complexity = PoseComplexityMethod::kSampled;
  // Threads that build the tree (the calling one included): 0 for one per
  // core (default_thread_count), 1 to build it on the calling thread alone
  // (for callers that build many trees in a pool of their own). The leaf
  // snapshots, the first candidate merges and, at every merge, the merged
  // node's snapshot and the two new candidates' C_pose halves are
  // independent; each lands in its own slot, and the tree is the same, bit
  // for bit, for every count.
  int threads = 0;
  // Pages that read right to left: snapshots show travel right to left
  // (SnapshotContext::right_to_left).
  bool right_to_left = false;
};

// Segments the motion (§5.1), makes a snapshot per leaf, then repeatedly
// merges the adjacent pair of least combining complexity (Eq. 9) until one
// root remains. `body` is analyze_body(poses), which the caller keeps for
// drawing the tree's snapshots. Deterministic. Throws RequestError for
// poses that are not normalised (require_normalized), a body analysis
// ("body") of other poses or a negative thread count ("threads").
SnapshotTree build_snapshot_tree(const Poses& poses, const BodyAnalysis& body,
                                 const TreeOptions& options = {});

}  // namespace dyncomic
