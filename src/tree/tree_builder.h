// Building the snapshot tree bottom-up by combining complexity (§5.2).
#pragma once

#include "motion/poses.h"
#include "tree/combining_complexity.h"
#include "tree/snapshot_tree.h"

namespace dyncomic {

// Segments the motion (§5.1), makes a snapshot per leaf, then repeatedly
// merges the adjacent pair of least combining complexity (Eq. 9) until one
// root remains. `poses` must be normalised (y-up, at least one frame);
// should its body height be 0 (a single joint, a body lying flat throughout),
// the largest extent of its joints stands in. Deterministic.
SnapshotTree build_snapshot_tree(const Poses& poses);

// Added by the tree stage: the same with a choice of how C_pose is evaluated
// (the exact form is for calibration and for measuring the sampled one).
struct TreeOptions {
  PoseComplexityMethod pose_complexity = PoseComplexityMethod::kSampled;
};
SnapshotTree build_snapshot_tree(const Poses& poses, const TreeOptions& options);

}  // namespace dyncomic
