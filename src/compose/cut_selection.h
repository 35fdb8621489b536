// Cuts shaped by what a user brings: preferred cut points (the boundaries
// of a caption track's cues) and a choice of panels to print.
#pragma once

#include <span>
#include <string_view>
#include <vector>

#include "dyncomic/compose/cut.h"
#include "dyncomic/tree/snapshot_tree.h"

namespace dyncomic {

// `cut` with a panel boundary at every preferred frame that lies within
// `tolerance` frames of a tree node boundary: each such frame snaps to the
// nearest node boundary (a frame where some node's range starts; the
// earlier on ties), and the panel across it is replaced by its children,
// down the tree, until that boundary is one of the cut's. Frames with no
// node boundary that near, or at a boundary the cut has already, change
// nothing. The result still tiles every frame exactly once.
Cut cut_at_preferred_frames(const SnapshotTree& tree, Cut cut, std::span<const int> frames,
                            int tolerance);

// The 1-based panel numbers a selection such as "3,5-7" names, ascending,
// each once. Throws RequestError ("panels_only") for text that is no list of
// numbers and ranges A-B (A ≤ B), or a number below 1.
std::vector<int> parse_panel_selection(std::string_view text);

}  // namespace dyncomic
