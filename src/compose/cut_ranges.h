// A cut given by its frame ranges: a comic picked by hand (on the explorer
// page, docs/explorer.md) printed exactly (§5.3).
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "dyncomic/common/frame_range.h"
#include "dyncomic/compose/cut.h"
#include "dyncomic/tree/snapshot_tree.h"

namespace dyncomic {

// The frame ranges of a cut's text: "FIRST-LAST" ranges (inclusive 0-based
// frames) separated by commas or white space, as "0-120,121-300,301-779";
// `#` starts a comment that runs to the end of its line (a plan file).
// With `file` empty the text is a parameter and a mistake throws
// RequestError ("cut"); else it was read from `file` and a mistake throws
// InputError at its line and column.
std::vector<FrameRange> parse_cut_ranges(std::string_view text, const std::string& file = "");

// The ranges as the text parse_cut_ranges reads: "0-120,121-300,301-779".
std::string cut_ranges_text(std::span<const FrameRange> ranges);

// The frame ranges of a cut's nodes, in order.
std::vector<FrameRange> cut_ranges(const SnapshotTree& tree, const Cut& cut);

// The cut whose nodes have exactly these frame ranges. Throws RequestError
// ("cut") unless every range is the range of a node of the tree (the message
// names the nodes nearest to it) and the ranges tile the tree's frames in
// order, each once.
Cut cut_of_ranges(const SnapshotTree& tree, std::span<const FrameRange> ranges);

// The number of nodes the error of cut_of_ranges names for a range that is
// no node: enough to see where the tree's boundaries lie around it.
inline constexpr int kNearestNodesNamed = 3;

}  // namespace dyncomic
