// The natural width of a snapshot's panel at the comic's fixed panel height.
#pragma once

namespace dyncomic {

// A panel is never wider than this many times its height. The picture of a
// long walk seen from the side can be 50 or more times as wide as high
// (SnapshotNode::aspect); unlimited it would need a row of its own on any page.
// Above this bound the picture is drawn scaled down inside the panel (with
// white space above and below), as a comic shows a long path small. 4 keeps
// such a panel within one row of an A4 or Letter page at the default panel
// height (content width 523 pt / 110 pt = 4.75) and is still twice the width of
// a single step or a standing pose (aspect 1–2), so wide panels stay wide.
inline constexpr double kMaxPanelAspect = 4.0;

// A panel is never narrower than this many times its height: the caption band
// under it holds the frame range and the time span (about 50 pt of 7 pt text),
// which a jump seen from the front (aspect ~0.3) would not leave room for.
inline constexpr double kMinPanelAspect = 0.75;

// Natural panel width in points of a picture of `aspect` (width / height) at
// `panel_height` points: panel_height × aspect limited to
// [kMinPanelAspect, kMaxPanelAspect] × panel_height, and never wider than
// `max_width` (the row or time bar the panel must fit in). A non-finite or
// non-positive aspect counts as 1 (a square panel).
double natural_panel_width(double aspect, double panel_height, double max_width);

}  // namespace dyncomic
