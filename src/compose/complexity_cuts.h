// Cuts of the snapshot tree by combining complexity (§6.1).
#pragma once

#include <vector>

#include "compose/cut.h"
#include "tree/snapshot_tree.h"

namespace dyncomic {

// The default comic: every internal node whose combining complexity is below
// `threshold` is collapsed (shown as one panel), read depth first (§6.1).
Cut cut_by_threshold(const SnapshotTree& tree, double threshold);

// The comics of every length, from 1 panel (the root) to one panel per leaf:
// result[k - 1] has k panels. Each is one step from the next: shortening
// collapses the collapsible node of least complexity, lengthening expands the
// displayed node of greatest complexity (§6.1).
std::vector<Cut> cut_sequence(const SnapshotTree& tree);

// The comic of exactly `panels` panels from that sequence; 1 <= panels <= leaf count.
Cut cut_with_panels(const SnapshotTree& tree, int panels);

}  // namespace dyncomic
