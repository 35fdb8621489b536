#include "dyncomic/document/timebar_document.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>

#include "dyncomic/common/error.h"
#include "dyncomic/document/captions.h"
#include "dyncomic/snapshot/snapshot_builder.h"

namespace dyncomic {
namespace {

constexpr const char* kTimebarSubject = "Comic-guided time bar (Choi et al. 2013, section 6.2)";
// Panels on the bar are inset this much on each side so their frames do not merge.
constexpr double kPanelInset = 0.75;
// Panels stay at least this wide once inset, points.
constexpr double kMinInsetPanelWidth = 1;
// The title line keeps this much of its height free below the text, points.
constexpr double kTitleGap = 2;
// Time ticks at least this far apart, points, so their labels never collide.
constexpr double kMinTickSpacing = 34;
// A tick label's box: the tick spacing less a point on each side.
constexpr double kTickLabelWidth = kMinTickSpacing - 2;
// Times within this fraction of a tick step count as equal (rounding of the
// step's multiples); the same in seconds for the motion's ends.
constexpr double kTickRounding = 1e-6;
constexpr double kTimeRounding = 1e-9;

// The smallest "nice" step (1, 2, 5 × 10^k seconds; or minutes) whose ticks
// are at least kMinTickSpacing apart on a bar of `points_per_second`.
double tick_step(double points_per_second) {
  static constexpr double kSteps[] = {0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1,   2,    5,   10,
                                      15,   30,   60,   120, 300, 600, 900, 1800, 3600};
  for (const double step : kSteps) {
    if (step * points_per_second >= kMinTickSpacing) return step;
  }
  return kSteps[std::size(kSteps) - 1];
}

std::string tick_label(double seconds, double step) {
  char text[32];
  if (std::abs(seconds) < step * kTickRounding) seconds = 0;  // no "-0" from rounding
  if (step >= 60) {
    const long total = std::lround(seconds);
    std::snprintf(text, sizeof text, "%ld:%02ld", total / 60, total % 60);
  } else {
    const int decimals = step >= 1 ? 0 : step >= 0.1 ? 1 : 2;
    std::snprintf(text, sizeof text, "%.*f", decimals, seconds);
  }
  return text;
}

// Where the axis and its labels go below a row of panels at `row_top`.
struct AxisPlace {
  double axis_y, labels_y, bottom;
};
AxisPlace axis_below(double row_top, double panel_height) {
  AxisPlace place{};
  place.axis_y = row_top + panel_height + kTimebarLinkHeight;
  place.labels_y = place.axis_y + kTimebarTimeTick + kTimebarLabelGap;
  place.bottom = place.labels_y + kTimebarLabelHeight;
  return place;
}

}  // namespace

double time_axis_band_height() {
  return kTimebarLinkHeight + kTimebarTimeTick + kTimebarLabelGap + kTimebarLabelHeight;
}

PageGeometry timebar_page(PageGeometry page, double bar_width, bool fit_to_bar) {
  page.caption_height = time_axis_band_height();
  page.rows_per_page = 0;
  if (fit_to_bar) {
    page.width = bar_width + page.margin_left + page.margin_right;
    page.height = axis_below(page.margin_top + page.header_height, page.panel_height).bottom +
                  page.footer_height + page.margin_bottom;
  }
  return page;
}

double timebar_figure_bar(double width) { return width - 2 * kTimebarMargin; }

Layout timebar_figure_layout(double width, double panel_height, bool titled) {
  if (!(timebar_figure_bar(width) >= panel_height / 2) || !(timebar_figure_bar(width) > 0)) {
    throw RequestError(
        "width", points_text(width),
        "too narrow for a time bar of panels " + points_text(panel_height) + " high");
  }
  if (!(panel_height >= kMinTimebarPanelHeight) || !std::isfinite(panel_height)) {
    throw RequestError("panel_height", points_text(panel_height),
                       "panels need 24 pt (8.5 mm) at least");
  }
  Layout layout;
  layout.name = "timebar";
  layout.source = "timebar";
  layout.caption.clear();
  PageGeometry& g = layout.geometry;
  g.margin_top = g.margin_right = g.margin_bottom = g.margin_left = kTimebarMargin;
  g.gutter = g.row_gutter = 0;
  g.header_height = titled ? kTimebarTitleHeight : 0;
  g.footer_height = 0;
  g.panel_height = panel_height;
  g.caption_height = time_axis_band_height();
  g.width = width;
  g.height = axis_below(g.margin_top + g.header_height, panel_height).bottom + g.margin_bottom;
  return layout;
}

ComicDocument make_timebar_document(const ComicSection& section, const Layout& layout,
                                    const std::string& title, bool title_line) {
  const Poses& poses = *section.poses;
  const SnapshotTree& tree = *section.tree;
  const PageGeometry& g = layout.geometry;
  const TextOrigin motion = TextOrigin::file(poses.source);
  std::vector<PanelPage> pages(1);
  pages[0].motion = section.name.empty() ? motion_name(poses) : section.name;
  pages[0].file = motion_file_name(poses);
  pages[0].motion_origin = motion;
  ComicDocument document = document_on_layout(std::move(pages), layout, title);
  document.subject = kTimebarSubject;
  DocumentPage& out = document.pages.front();
  // The plan's one row (plan_pages, kTimebar).
  const RowLayout* row = nullptr;
  if (!section.plan->pages.empty() && !section.plan->pages[0].rows.empty())
    row = &section.plan->pages[0].rows[0];

  TimeAxis axis;
  axis.x = g.margin_left;
  axis.width = row != nullptr ? row->width : g.content_width();
  const double row_top = row != nullptr ? row->y : g.margin_top + g.header_height;
  const AxisPlace place = axis_below(row_top, g.panel_height);
  axis.y = place.axis_y;
  if (title_line && !title.empty()) {
    out.title = PlacedText{title,
                           {axis.x, g.margin_top, axis.width, g.header_height - kTitleGap},
                           FontRole::kHeader,
                           TextAlign::kLeft,
                           VerticalAlign::kMiddle,
                           TextOrigin::field("title")};
  }
  const int frames = poses.frame_count;
  const auto axis_x = [&](double frame) {
    return frames <= 0 ? axis.x : axis.x + axis.width * frame / frames;
  };
  if (row != nullptr) {
    for (const PanelPlacement& placement : row->panels) {
      const Snapshot& snapshot = tree.nodes.at(static_cast<std::size_t>(placement.node)).snapshot;
      const Rect inset{placement.panel.x + kPanelInset, placement.panel.y,
                       std::max(placement.panel.w - 2 * kPanelInset, kMinInsetPanelWidth),
                       placement.panel.h};
      out.panels.push_back({inset, make_scene(poses, *section.body, snapshot), std::nullopt});
      axis.links.push_back({inset.x, inset.x + inset.w, inset.y + inset.h,
                            axis_x(placement.frames.first), axis_x(placement.frames.last + 1)});
      axis.boundaries.push_back(axis_x(placement.frames.first));
    }
  }
  axis.boundaries.push_back(axis_x(frames));

  const double seconds = frames * poses.frame_time;
  if (seconds > 0) {
    const double step = tick_step(axis.width / seconds);
    const double offset = poses.first_source_frame * poses.frame_time;
    // Ticks at round times of the file's clock.
    const double first_tick = std::ceil(offset / step - kTimeRounding) * step;
    for (double t = first_tick; t <= offset + seconds + kTimeRounding; t += step) {
      const double x = axis.x + axis.width * (t - offset) / seconds;
      std::string text = tick_label(t, step);
      if (t + step > offset + seconds + kTimeRounding) text += step >= 60 ? "" : " s";
      const double left = std::clamp(x - kTickLabelWidth / 2, 0.0, g.width - kTickLabelWidth);
      axis.ticks.push_back(
          {x, PlacedText{text,
                         {left, place.labels_y, kTickLabelWidth, kTimebarLabelHeight},
                         FontRole::kCaption,
                         TextAlign::kCenter,
                         VerticalAlign::kTop,
                         TextOrigin::field("title")}});
    }
  }
  out.axis = std::move(axis);
  return document;
}

}  // namespace dyncomic
