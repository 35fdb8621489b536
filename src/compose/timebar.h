// The comic-guided time bar (§6.2).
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

// The comic for a time bar `bar_width` points wide with panels
// `panel_height` high: the cut whose panels' shares of the bar best match
// their shares of the frames (Eq. 10), by the paper's one-step
// collapse/expand search (Eq. 11, read as argmin).
TimebarComic fit_timebar(const SnapshotTree& tree, double bar_width, double panel_height);

}  // namespace dyncomic
