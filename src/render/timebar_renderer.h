// The comic-guided time bar (§6.2, Fig. 4 of the paper) as a figure: the
// panels of the best-matching comic side by side over a time axis, each
// joined to the stretch of the axis its frames cover.
#pragma once

#include <string>
#include <vector>

#include "dyncomic/compose/page_layout.h"
#include "dyncomic/layout/comic_template.h"
#include "dyncomic/motion/poses.h"
#include "dyncomic/render/output_format.h"
#include "dyncomic/snapshot/body_model.h"
#include "dyncomic/snapshot/scene2d.h"
#include "dyncomic/tree/snapshot_tree.h"

namespace dyncomic {

struct TimebarPanel {
  Scene2D scene;
  FrameRange frames;  // 0-based frames of the poses
  double width = 0;   // on the bar, points (the widths sum to the bar width)
};

struct TimebarFigure {
  std::vector<TimebarPanel> panels;  // in time order, tiling all frames
  int frame_count = 0;
  double frame_time = 0;       // seconds per frame
  int first_source_frame = 0;  // file frame of frame 0 (a --frames selection)
  double width = 0;            // the whole figure, points
  double panel_height = 0;     // points
  std::string title;           // drawn above the bar when not empty; the PDF title
  std::string text_origin;     // named in messages about the title's text
};

// Margin around the figure, points (3 mm): room for the frame strokes and labels.
inline constexpr double kTimebarMargin = 3 * 72.0 / 25.4;

// Where everything of the figure goes, points (y down).
struct TimebarGeometry {
  double page_width = 0, page_height = 0;
  double bar_x = 0, bar_width = 0;  // the axis spans [bar_x, bar_x + bar_width]
  double title_y = 0, title_height = 0;
  double axis_y = 0;  // the axis line
  double labels_y = 0, labels_height = 0;
  std::vector<Rect> panels;
};

// The bar's width for a figure `width` points wide: what fit_timebar needs.
double timebar_bar_width(double width);

TimebarGeometry timebar_geometry(const TimebarFigure& figure);

// The axis position of the start of frame `frame` (0-based; frame_count is the end).
double timebar_axis_x(const TimebarGeometry& geometry, const TimebarFigure& figure, double frame);

// The figure as bytes of `options.format` (one page). Deterministic.
std::string render_timebar(const TimebarFigure& figure, const ComicTemplate& look,
                           const RenderOptions& options);

// The figure of a motion: fit_timebar (§6.2) for a bar of
// timebar_bar_width(width) with panels `panel_height` high, the panels'
// scenes from make_scene. Throws std::invalid_argument when the width
// leaves no bar.
TimebarFigure make_timebar_figure(const Poses& poses, const BodyModel& body,
                                  const SnapshotTree& tree, double width, double panel_height,
                                  const std::string& title);

}  // namespace dyncomic
