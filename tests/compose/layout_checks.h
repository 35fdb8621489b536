// The properties every planned comic must have (docs/composition.md),
// as gtest expectations, for synthetic and real trees alike.
#pragma once

#include "dyncomic/compose/page_layout.h"
#include "dyncomic/tree/snapshot_tree.h"

namespace dyncomic::testing {

// Expects of `layout` planned from `tree`: the panels, read page by page, row
// by row, tile all frames in order, each with its node's frames; every panel
// and caption rectangle lies inside the page margins (and below the header,
// above the footer); no two rectangles of a page overlap; no page or row is
// empty; each row's panels lie within its width from the left margin.
void expect_valid_layout(const SnapshotTree& tree, const PageLayout& layout);

// The panels of `layout` in reading order.
std::vector<PanelPlacement> panels_in_order(const PageLayout& layout);

}  // namespace dyncomic::testing
