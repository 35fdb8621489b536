// Building the snapshot tree bottom-up by combining complexity (§5.2).
#pragma once

#include "dyncomic/motion/poses.h"
#include "dyncomic/tree/combining_complexity.h"
#include "dyncomic/tree/snapshot_tree.h"

namespace dyncomic {

// Segments the motion (§5.1), makes a snapshot per leaf, then repeatedly
// merges the adjacent pair of least combining complexity (Eq. 9) until one
// root remains. `poses` must be normalised (normalize_poses: y-up, body
// height > 0) and hold at least one frame. Deterministic.
SnapshotTree build_snapshot_tree(const Poses& poses);

// Added by the tree stage: the same with a choice of how C_pose is evaluated
// (the exact form is for calibration and for measuring the sampled one).
struct TreeOptions {
  PoseComplexityMethod pose_complexity = PoseComplexityMethod::kSampled;
};
SnapshotTree build_snapshot_tree(const Poses& poses, const TreeOptions& options);

}  // namespace dyncomic
