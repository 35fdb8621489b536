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
  // Pages that read right to left: snapshots show travel right to left
  // (SnapshotContext::right_to_left).
  bool right_to_left = false;
};

// Segments the motion (§5.1), makes a snapshot per leaf, then repeatedly
// merges the adjacent pair of least combining complexity (Eq. 9) until one
// root remains. `body` is analyze_body(poses), which the caller keeps for
// drawing the tree's snapshots. Deterministic. Throws RequestError for
// poses that are not normalised (require_normalized) or a body analysis
// ("body") of other poses.
SnapshotTree build_snapshot_tree(const Poses& poses, const BodyAnalysis& body,
                                 const TreeOptions& options = {});

}  // namespace dyncomic
