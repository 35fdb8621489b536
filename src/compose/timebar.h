// The comic-guided time bar (§6.2).
//
// Panels sit side by side on the bar with no gutter between them, so that the
// bar is a ruler: panel i spans the bar's share of the frames it covers, as far
// as the stretch bound allows.
#pragma once

#include <vector>

#include "compose/cut.h"
#include "tree/snapshot_tree.h"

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
// The search starts from the comic of the §6.1 sequence (cut_sequence) of
// least mismatch and then, as the paper does on every change of bar width,
// tries every comic one collapse or one expansion away and moves to the best of
// them while that lowers the mismatch; it stops where none does. The final
// widths fill the bar exactly (Σ widths == bar_width) and move each panel
// towards its frames within kTimebarMaxStretch. Natural widths are
// natural_panel_width() limited to the bar. Requires bar_width > 0.
TimebarComic fit_timebar(const SnapshotTree& tree, double bar_width, double panel_height);

// Eq. 10 for `cut`: Σ_i (|r_i| / |r_entire| − width(s_i) / b)², with width(s_i)
// the natural width at `panel_height` limited to the bar.
double timebar_mismatch(const SnapshotTree& tree, const Cut& cut, double bar_width,
                        double panel_height);

}  // namespace dyncomic
