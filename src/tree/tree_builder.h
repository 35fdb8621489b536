// Building the snapshot tree bottom-up by combining complexity (§5.2).
#pragma once

#include "motion/poses.h"
#include "tree/snapshot_tree.h"

namespace dyncomic {

// Segments the motion (§5.1), makes a snapshot per leaf, then repeatedly
// merges the adjacent pair of least combining complexity (Eq. 9) until one
// root remains. `poses` must be normalised. Deterministic.
SnapshotTree build_snapshot_tree(const Poses& poses);

}  // namespace dyncomic
