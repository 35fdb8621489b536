#include "dyncomic/render/timebar_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "dyncomic/compose/timebar.h"
#include "dyncomic/render/panel_painter.h"
#include "dyncomic/render/render_surface.h"
#include "dyncomic/render/text_box.h"
#include "dyncomic/snapshot/snapshot_builder.h"

namespace dyncomic {
namespace {

// Heights of the figure's bands, points: the links from panels to the axis
// (8 mm: steep enough to read which stretch is whose), the tick labels, the
// title.
constexpr double kLinkHeight = 8 * 72.0 / 25.4;
constexpr double kLabelHeight = 9;
constexpr double kTitleHeight = 13;
// Panels on the bar are inset this much on each side so their frames do not merge.
constexpr double kPanelInset = 0.75;
// Tick marks, points: panel boundaries stand above the axis, time ticks below.
constexpr double kBoundaryTick = 4;
constexpr double kTimeTick = 2.5;
// Time ticks at least this far apart, points, so their labels never collide.
constexpr double kMinTickSpacing = 34;
// Link fill: the template's link colour at this opacity.
constexpr double kLinkOpacity = 0.28;

void set_color(cairo_t* cr, const Color& c, double alpha = 1) {
  cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a * alpha);
}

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
  if (std::abs(seconds) < step * 1e-6) seconds = 0;  // no "-0" from rounding
  if (step >= 60) {
    const long total = std::lround(seconds);
    std::snprintf(text, sizeof text, "%ld:%02ld", total / 60, total % 60);
  } else {
    const int decimals = step >= 1 ? 0 : step >= 0.1 ? 1 : 2;
    std::snprintf(text, sizeof text, "%.*f", decimals, seconds);
  }
  return text;
}

}  // namespace

double timebar_bar_width(double width) { return width - 2 * kTimebarMargin; }

TimebarGeometry timebar_geometry(const TimebarFigure& figure) {
  TimebarGeometry g;
  g.page_width = figure.width;
  g.bar_x = kTimebarMargin;
  g.bar_width = timebar_bar_width(figure.width);
  double y = kTimebarMargin;
  if (!figure.title.empty()) {
    g.title_y = y;
    g.title_height = kTitleHeight;
    y += kTitleHeight;
  }
  double x = g.bar_x;
  for (const TimebarPanel& panel : figure.panels) {
    g.panels.push_back(
        {x + kPanelInset, y, std::max(panel.width - 2 * kPanelInset, 1.0), figure.panel_height});
    x += panel.width;
  }
  y += figure.panel_height + kLinkHeight;
  g.axis_y = y;
  g.labels_y = y + kTimeTick + 1;
  g.labels_height = kLabelHeight;
  g.page_height = g.labels_y + kLabelHeight + kTimebarMargin;
  return g;
}

double timebar_axis_x(const TimebarGeometry& geometry, const TimebarFigure& figure, double frame) {
  if (figure.frame_count <= 0) return geometry.bar_x;
  return geometry.bar_x + geometry.bar_width * frame / figure.frame_count;
}

std::string render_timebar(const TimebarFigure& figure, const ComicTemplate& look,
                           const RenderOptions& options) {
  const TimebarGeometry g = timebar_geometry(figure);
  SurfaceRequest request;
  request.page_width = g.page_width;
  request.page_height = g.page_height;
  request.title = figure.title;
  request.subject = "Comic-guided time bar (Choi et al. 2013, section 6.2)";
  return render_pages(request, options, [&](cairo_t* cr, int) {
    set_color(cr, look.page_color);
    cairo_paint(cr);
    if (!figure.title.empty()) {
      FontStyle title = look.header_font;
      title.align = TextAlign::kLeft;
      draw_text_box(cr, figure.title, {g.bar_x, g.title_y, g.bar_width, g.title_height - 2}, title,
                    VerticalAlign::kMiddle, figure.text_origin);
    }
    // Links first, so the panels' frames and the axis lie over their edges.
    const double bottom = g.panels.empty() ? g.axis_y : g.panels[0].y + g.panels[0].h;
    for (std::size_t i = 0; i < figure.panels.size(); ++i) {
      const Rect& p = g.panels[i];
      const double a = timebar_axis_x(g, figure, figure.panels[i].frames.first);
      const double b = timebar_axis_x(g, figure, figure.panels[i].frames.last + 1);
      cairo_move_to(cr, p.x, bottom);
      cairo_line_to(cr, p.x + p.w, bottom);
      cairo_line_to(cr, b, g.axis_y);
      cairo_line_to(cr, a, g.axis_y);
      cairo_close_path(cr);
      set_color(cr, look.timebar.link, kLinkOpacity);
      cairo_fill_preserve(cr);
      set_color(cr, look.timebar.link);
      cairo_set_line_width(cr, 0.5);
      cairo_stroke(cr);
    }
    for (std::size_t i = 0; i < figure.panels.size(); ++i)
      paint_panel(cr, figure.panels[i].scene, g.panels[i], look);

    // The axis, panel boundaries above it, time ticks and labels below.
    set_color(cr, look.timebar.axis);
    cairo_set_line_width(cr, look.timebar.axis_width);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_SQUARE);
    cairo_move_to(cr, g.bar_x, g.axis_y);
    cairo_line_to(cr, g.bar_x + g.bar_width, g.axis_y);
    cairo_stroke(cr);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
    cairo_set_line_width(cr, std::max(0.4, look.timebar.axis_width * 0.75));
    for (std::size_t i = 0; i <= figure.panels.size(); ++i) {
      const double frame =
          i < figure.panels.size() ? figure.panels[i].frames.first : figure.frame_count;
      const double x = timebar_axis_x(g, figure, frame);
      cairo_move_to(cr, x, g.axis_y - kBoundaryTick);
      cairo_line_to(cr, x, g.axis_y);
    }
    cairo_stroke(cr);
    const double seconds = figure.frame_count * figure.frame_time;
    if (seconds <= 0) return;
    const double step = tick_step(g.bar_width / seconds);
    const double offset = figure.first_source_frame * figure.frame_time;
    // Ticks at round times of the file's clock.
    const double first_tick = std::ceil(offset / step - 1e-9) * step;
    FontStyle label = look.caption_font;
    label.align = TextAlign::kCenter;
    for (double t = first_tick; t <= offset + seconds + 1e-9; t += step) {
      const double x = g.bar_x + g.bar_width * (t - offset) / seconds;
      set_color(cr, look.timebar.axis);
      cairo_move_to(cr, x, g.axis_y);
      cairo_line_to(cr, x, g.axis_y + kTimeTick);
      cairo_stroke(cr);
      std::string text = tick_label(t, step);
      if (t + step > offset + seconds + 1e-9) text += step >= 60 ? "" : " s";
      const double box = kMinTickSpacing - 2;
      const double left = std::clamp(x - box / 2, 0.0, g.page_width - box);
      draw_text_box(cr, text, {left, g.labels_y, box, g.labels_height}, label, VerticalAlign::kTop,
                    figure.text_origin);
    }
  });
}

TimebarFigure make_timebar_figure(const Poses& poses, const BodyModel& body,
                                  const SnapshotTree& tree, double width, double panel_height,
                                  const std::string& title) {
  const double bar = timebar_bar_width(width);
  if (!(bar > 0)) throw std::invalid_argument("the time bar's width leaves no room for a bar");
  const TimebarComic comic = fit_timebar(tree, bar, panel_height);
  TimebarFigure figure;
  figure.frame_count = poses.frame_count;
  figure.frame_time = poses.frame_time;
  figure.first_source_frame = poses.first_source_frame;
  figure.width = width;
  figure.panel_height = panel_height;
  figure.title = title;
  figure.text_origin = "--title";
  for (std::size_t i = 0; i < comic.cut.nodes.size(); ++i) {
    const SnapshotNode& node = tree.nodes.at(static_cast<std::size_t>(comic.cut.nodes[i]));
    figure.panels.push_back(
        {make_scene(poses, body, node.snapshot), node.snapshot.range, comic.widths.at(i)});
  }
  return figure;
}

}  // namespace dyncomic
