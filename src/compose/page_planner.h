// Planning pages: from a tree and page geometry to a PageLayout (§6.3).
//
// How the modes fill pages (docs/composition.md says more):
// - kPanels, kThreshold, kDefault, kCut: the cut is given (kCut: by its
//   frame ranges, cut_of_ranges) (cut_with_panels,
//   cut_by_threshold); its panels are wrapped into the number of rows of least
//   §6.3 cost (wrap_rows_any_count) among rows that justification need not
//   shrink below kMinRowScale, and the rows are spread as evenly as
//   possible over as few pages as hold them, so no page is left nearly empty.
//   The row breaks are one optimum over all rows, so each page's breaks are
//   optimal for that page's panels too.
// - kFit (§6.3, "by window area"): one page of R rows (rows_per_page()); the
//   target length is R × row width (plus the gutters the R − 1 breaks remove);
//   the comic of the §6.1 sequence that fits it best; then its k panels in
//   exactly min(R, k) rows by wrap_rows, whose cost is PageLayout::row_cost.
//   Only when even the comic of all leaves is shorter than those rows (a
//   short motion on a large page) the row count is the best one up to min(R, k).
// - kTimebar (§6.2): one page, one row as wide as the bar (fit_timebar).
//
// Pages that are full: where the geometry lets the panel height vary
// (PageGeometry::panel_height_varies, a layout's max-height), it is chosen
// from panel_height to panel_height_max in steps of kPanelHeightStep. A given
// comic (kPanels, kThreshold, kDefault) takes the height at which its panels
// cover the most of its pages (summed page_fill) among those that keep it on
// as few pages as the least height does, so a short motion's comic uses big
// panels instead of a third of a page; its rows fill every page but the last
// (rather than being spread evenly over the pages). kFit runs §6.3 at every height —
// the comic of the §6.1 sequence that fits that height's R rows, its exact
// row breaks — and takes the lowest height whose page the panels fill well
// (page_fill; kFitWellFilled, kFitFillSlack). kTimebar keeps the least height.
#pragma once

#include <string>
#include <vector>

#include "dyncomic/common/frame_range.h"
#include "dyncomic/compose/page_layout.h"
#include "dyncomic/tree/snapshot_tree.h"

namespace dyncomic {

struct PlanRequest {
  enum class Mode { kDefault, kPanels, kThreshold, kFit, kTimebar, kCut };
  Mode mode = Mode::kDefault;
  int panels = 0;            // kPanels
  double threshold = 0;      // kThreshold
  double timebar_width = 0;  // kTimebar: bar width in points
  // kCut: the panels' frame ranges, each a node of the tree (cut_of_ranges),
  // tiling the frames in order: a comic picked by hand.
  std::vector<FrameRange> cut = {};
  // Preferred cut points (the boundaries of a caption track's cues): frames
  // where a panel should start; each within `preferred_tolerance` frames of
  // a tree node boundary snaps to it and splits the panel across it
  // (cut_at_preferred_frames). kDefault, kPanels and kThreshold only, after
  // their cut is chosen (so kPanels may end with more panels than asked).
  std::vector<int> preferred_frames{};
  int preferred_tolerance = 0;
  // Only these panels of the comic (1-based numbers, ascending), laid out on
  // pages as a comic of their own but keeping their numbers
  // (PanelPlacement::number); empty: every panel. Not with kFit, kTimebar.
  std::vector<int> only_panels{};
};

// The combining complexity below which kDefault collapses a node (§6.1's
// default comic): 1.5 is the complexity of merging two halves of a τ-second
// duration (5 s, combining_complexity.h) whose views and poses are alike, so
// the default comic shows no such duration undivided. Calibrated on the 184
// motions of ../shared/data (docs/composition.md): the median motion's
// default comic has 3 panels (10 % of motions 1, 90 % at most 6; 26 motions
// one panel), as at the threshold 0.5 of the trees before C'length counted
// the merged duration. A motion's default comic grows with its duration: a
// 10-minute capture gets hundreds of panels (--fit and --panels give shorter
// ones). Recalibrate when the scale of Eq. 9 changes.
inline constexpr double kDefaultComplexityThreshold = 1.5;

// The step between the panel heights tried: a millimetre, finer than any
// difference a reader sees between two panel heights.
inline constexpr double kPanelHeightStep = 72.0 / 25.4;
// Fills this close are equal (a fraction of a point's area on a page).
inline constexpr double kFillTolerance = 1e-9;
// --fit takes the lowest panel height whose page its panels fill well: at
// least kFitWellFilled of the content area, or within kFitFillSlack of the
// fullest page where none is filled that well. More panels show more of the
// motion; a long motion's wide pictures fill any row, and at the fullest
// page a ten-minute motion would be two panels. A short motion's three
// panels of 40 mm fill 30% of an A4 page: it gets taller ones.
inline constexpr double kFitWellFilled = 0.7;
inline constexpr double kFitFillSlack = 0.05;

// The share of the content area (content width × content height) that the
// panels of `page` cover, captions not counted.
double page_fill(const PageLayoutPage& page, const PageGeometry& geometry);

// The number of rows on a page: geometry.rows_per_page when set, else as many
// panel + caption bands (with the row gutter between them) as fit the content
// height. 0 when not even one fits.
int rows_per_page(const PageGeometry& geometry);

// Everything about a request that can be checked without the tree: throws
// RequestError naming the field when the geometry has a problem ("page",
// page_geometry_problem), kPanels asks for fewer than 1 panel ("panels"),
// the threshold is not a finite number ("threshold"), the time bar is not
// positive or longer than the page's content width ("timebar_width"), kCut
// gives no ranges ("cut"), or preferred frames or a panel selection go with
// kFit or kTimebar ("preferred_frames", "panels_only").
void check_plan_request(const PageGeometry& geometry, const PlanRequest& request);

// Lays the requested comic out on pages of `geometry`, its panels numbered
// 1, 2, ... in time order (or as only_panels says). Throws RequestError as
// check_plan_request does, ("panels") when kPanels asks for more panels than
// the tree has leaves, ("cut") when kCut's ranges are not nodes of the tree
// tiling its frames (cut_of_ranges), and ("panels_only") when the selection
// names a panel the comic does not have.
PageLayout plan_pages(const SnapshotTree& tree, const PageGeometry& geometry,
                      const PlanRequest& request);

// The mode's name in the plan: "default", "panels", "threshold", "fit", "timebar", "cut".
std::string plan_mode_name(PlanRequest::Mode mode);

// The plan as JSON (schema in docs/composition.md): page (width, height,
// margins [top, right, bottom, left], gutter), mode, pages → rows (y, height,
// width, panels → node, first, last, x, y, w, h, natural_w), and row_cost for
// "fit". Lengths in points. Deterministic: the same layout gives the same bytes.
std::string page_layout_json(const PageLayout& layout);

}  // namespace dyncomic
