// The comic-guided time bar (§6.2).
//
// Panels sit side by side on the bar with no gutter between them, so that the
// bar is a ruler: panel i spans the bar's share of the frames it covers, as far
// as the stretch bound allows.
#pragma once

#include <vector>

#include "dyncomic/compose/cut.h"
#include "dyncomic/tree/snapshot_tree.h"

namespace dyncomic {

struct TimebarComic {
  Cut cut;
  std::vector<double> natural_widths;  // width(s_i) at the panel height, points
  std::vector<double> widths;          // after stretching towards each panel's frames
  double mismatch = 0;                 // Eq. 10 of the chosen cut (natural widths)
};

// How far the final widths may move towards the panels' frames (§6.2: "the
// widths of each snapshot can be slightly adjusted for the finer matching"):
// each panel's width stays within this factor of its natural width scaled to
// fill the bar, either way. 1.25, as for justified rows (kMaxRowStretch): the
// picture is centred in its panel and a quarter more width still reads as its
// own panel; a panel whose frames claim more of the bar than that keeps
// its content's width, and its neighbours move by the difference.
inline constexpr double kTimebarMaxStretch = 1.25;

// The comic for a time bar `bar_width` points wide with panels
// `panel_height` high: the cut whose panels' shares of the bar best match
// their shares of the frames (Eq. 10), by the paper's one-step
// collapse/expand search (Eq. 11, read as argmin).
//
// Where the search starts decides where it stops: from the comic of all
// leaves (the paper's long bar) it can stop far from the best comic (on an
// 11.6-minute motion and a 3,000 pt bar: 452 panels of mismatch 0.40 where 64
// panels reach 0.13). Eq. 10 is a sum over the shown panels, so
// the best comic of all is found exactly in one pass over the tree
// (least_mismatch_cut); the search starts there and confirms that no comic
// one collapse or expansion away matches better. The final widths fill the
// bar exactly (Σ widths == bar_width) and move each panel towards its frames
// within kTimebarMaxStretch. Natural widths are natural_panel_width() limited
// to the bar. Throws RequestError ("timebar_width", "panel_height") unless
// both are positive and finite.
TimebarComic fit_timebar(const SnapshotTree& tree, double bar_width, double panel_height);

// The cut of least Eq. 10 mismatch among all cuts of the tree, exactly:
// best(v) = min(term(v), best(left) + best(right)), one pass from the leaves
// up (ties: the node itself, so fewer panels). O(n).
Cut least_mismatch_cut(const SnapshotTree& tree, double bar_width, double panel_height);

// The paper's search (§6.2) from `start`: among the comics one expansion (a
// shown internal node) or one collapse (a node whose two children are shown)
// away, move to the one of least mismatch while it is lower (Eq. 11 as
// argmin); stop where none is. What an interactive time bar does on each
// change of its width, starting from the comic it showed.
Cut timebar_search(const SnapshotTree& tree, const Cut& start, double bar_width,
                   double panel_height);

// Eq. 10 for `cut`: Σ_i (|r_i| / |r_entire| − width(s_i) / b)², with width(s_i)
// the natural width at `panel_height` limited to the bar.
double timebar_mismatch(const SnapshotTree& tree, const Cut& cut, double bar_width,
                        double panel_height);

}  // namespace dyncomic
