// Cuts of the snapshot tree by combining complexity (§6.1).
//
// How we read §6.1. Showing a node as one panel ("collapsing" it) hides its
// whole subtree (§6: "detached with all its children"). The paper lengthens a
// comic by expanding the displayed node of greatest combining complexity and
// shortens it by collapsing the collapsible node of least complexity. Starting
// from the root, the lengthening rule unfolds the tree in one fixed order,
// expansion_order(); the comic of k panels is the root after its first k − 1
// expansions, and shortening undoes the last expansion. Where complexities
// grow towards the root (a parent at least as complex as its children, what
// bottom-up merging of the least complex pair tends to give), the undone
// expansion is exactly the collapsible node of least complexity. Where a child
// is more complex than its parent, the child cannot be shown before its parent
// is expanded anyway; the order then ranks each node by the least complexity
// on its path from the root, which is also what makes every threshold cut
// (cut_by_threshold) a member of the sequence.
#pragma once

#include <span>
#include <vector>

#include "dyncomic/compose/cut.h"
#include "dyncomic/tree/snapshot_tree.h"

namespace dyncomic {

// The default comic: every internal node whose combining complexity is below
// `threshold` is collapsed (shown as one panel), read depth first (§6.1).
// Nodes at or above the threshold are expanded unless an ancestor is collapsed.
Cut cut_by_threshold(const SnapshotTree& tree, double threshold);

// The comics of every length, from 1 panel (the root) to one panel per leaf:
// result[k - 1] has k panels. Each is one step from the next: shortening
// collapses the collapsible node of least complexity, lengthening expands the
// displayed node of greatest complexity (§6.1).
std::vector<Cut> cut_sequence(const SnapshotTree& tree);

// The comic of exactly `panels` panels from that sequence. Throws
// RequestError ("panels") unless 1 <= panels <= leaf count.
Cut cut_with_panels(const SnapshotTree& tree, int panels);

// The internal nodes in the order the lengthening rule expands them, starting
// from the root: each is the displayed internal node of greatest combining
// complexity once the ones before it are expanded (ties: the earlier frames
// first). Its size is leaf_count() − 1. O(n log n).
std::vector<int> expansion_order(const SnapshotTree& tree);

// The comic after the first `expansions` nodes of `order` (expansion_order())
// are expanded: expansions + 1 panels, depth first. 0 <= expansions <= order.size().
Cut cut_after_expansions(const SnapshotTree& tree, std::span<const int> order, int expansions);

}  // namespace dyncomic
