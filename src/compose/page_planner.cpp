#include "dyncomic/compose/page_planner.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numeric>
#include <optional>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "dyncomic/common/error.h"
#include "dyncomic/compose/complexity_cuts.h"
#include "dyncomic/compose/cut_ranges.h"
#include "dyncomic/compose/cut_selection.h"
#include "dyncomic/compose/panel_width.h"
#include "dyncomic/compose/row_wrapping.h"
#include "dyncomic/compose/timebar.h"
#include "dyncomic/page/length.h"

namespace dyncomic {
namespace {

// A time bar may exceed the content width by this fraction (rounding of a
// strip page computed for it).
constexpr double kContentWidthRounding = 1e-12;

// "0.5", "inf": a threshold as a message quotes it.
std::string number_text(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

// The vertical space one row takes: its panels, their caption band, and the
// gap to the next row.
double row_pitch(const PageGeometry& g) { return g.panel_height + g.caption_height + g.row_gutter; }

double content_top(const PageGeometry& g) { return g.margin_top + g.header_height; }

// A panel placed at `x` on the row at `y`, its caption band below it.
PanelPlacement place_panel(const SnapshotTree& tree, int node, double x, double y, double width,
                           double natural_width, const PageGeometry& g) {
  PanelPlacement placement;
  placement.node = node;
  placement.frames = tree.nodes[node].snapshot.range;
  placement.panel = {x, y, width, g.panel_height};
  placement.caption = {x, y + g.panel_height, width, g.caption_height};
  placement.natural_width = natural_width;
  return placement;
}

// One row of `nodes` with `widths` (already justified), from the left margin.
RowLayout place_row(const SnapshotTree& tree, std::span<const int> nodes,
                    std::span<const double> natural, std::span<const double> widths, double y,
                    double row_width, double gutter, const PageGeometry& g) {
  RowLayout row;
  row.y = y;
  row.height = g.panel_height;
  row.width = row_width;
  const double left = g.margin_left, right = g.margin_left + row_width;
  double x = left;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    // Rounding must not carry the last panel past the row's end.
    const double width = std::min(widths[i], right - x);
    row.panels.push_back(place_panel(tree, nodes[i], x, y, width, natural[i], g));
    x += width + gutter;
  }
  return row;
}

std::vector<double> natural_widths_of(const SnapshotTree& tree, const Cut& cut,
                                      const PageGeometry& g) {
  std::vector<double> widths;
  widths.reserve(cut.nodes.size());
  for (const int node : cut.nodes)
    widths.push_back(
        natural_panel_width(tree.nodes[node].aspect, g.panel_height, g.content_width()));
  return widths;
}

// The rows of `breaks` over the panels of `cut`, justified; paginate() sets
// their places on the page.
std::vector<RowLayout> place_rows(const SnapshotTree& tree, const Cut& cut,
                                  std::span<const double> natural, const RowBreaks& breaks,
                                  const PageGeometry& g) {
  std::vector<RowLayout> rows;
  const std::span<const int> nodes(cut.nodes);
  for (std::size_t r = 0; r < breaks.row_starts.size(); ++r) {
    const std::size_t first = breaks.row_starts[r];
    const std::size_t end =
        r + 1 < breaks.row_starts.size() ? breaks.row_starts[r + 1] : cut.nodes.size();
    const auto row_natural = natural.subspan(first, end - first);
    const std::vector<double> widths = justify_row(row_natural, g.gutter, g.content_width());
    rows.push_back(place_row(tree, nodes.subspan(first, end - first), row_natural, widths, 0,
                             g.content_width(), g.gutter, g));
  }
  return rows;
}

// Moves the rows onto pages: `rows_on_page[p]` rows on page p, top down.
std::vector<PageLayoutPage> paginate(std::vector<RowLayout> rows,
                                     const std::vector<int>& rows_on_page, const PageGeometry& g) {
  std::vector<PageLayoutPage> pages;
  std::size_t next = 0;
  for (const int count : rows_on_page) {
    PageLayoutPage page;
    for (int r = 0; r < count; ++r, ++next) {
      RowLayout row = std::move(rows[next]);
      const double y = content_top(g) + r * row_pitch(g);
      row.y = y;
      for (PanelPlacement& panel : row.panels) {
        panel.panel.y = y;
        panel.caption.y = y + g.panel_height;
        // Right to left: the row mirrored within its width, the comic's
        // first panel at the right margin.
        if (g.right_to_left) {
          panel.panel.x = 2 * g.margin_left + row.width - panel.panel.x - panel.panel.w;
          panel.caption.x = panel.panel.x;
        }
      }
      page.rows.push_back(std::move(row));
    }
    pages.push_back(std::move(page));
  }
  assert(next == rows.size());
  return pages;
}

// `rows` rows over as few pages of `per_page` rows as hold them, spread as
// evenly as possible (the earlier pages take the one extra row): 11 rows of 5
// a page make pages of 4, 4 and 3 rows, not 5, 5 and 1; with `full_pages`,
// 5, 5 and 1.
std::vector<int> spread_rows(int rows, int per_page, bool full_pages) {
  const int pages = (rows + per_page - 1) / per_page;
  if (full_pages) {
    // Every page full but the last, which takes what is left (pages that are full).
    std::vector<int> counts(pages, per_page);
    counts.back() = rows - per_page * (pages - 1);
    return counts;
  }
  std::vector<int> counts(pages, rows / pages);
  for (int p = 0; p < rows % pages; ++p) ++counts[p];
  return counts;
}

// §6.3: the comic of the §6.1 sequence whose length best fits `rows` rows of
// the content width. A comic's length is its panels' natural widths with a
// gutter between each two; broken into `rows` rows it loses rows − 1 gutters,
// so the target is rows × width + (rows − 1) × gutter. The choice is the
// longest comic not longer than the target, or the next one when that
// overshoots by less than the former falls short. As the target grows, the
// longest comic within it can only get longer (with widths capped at the row
// width, a comic within the target has at most as many capped panels as rows,
// so its length grows with a wider page by no more than the target does), and
// the overshooting one only gets closer: a larger page does not get fewer
// panels (checked on real and random trees over grids of page sizes).
Cut fit_window(const SnapshotTree& tree, const PageGeometry& g, int rows) {
  const std::vector<int> order = expansion_order(tree);
  const double target = rows * g.content_width() + (rows - 1) * g.gutter;
  const auto width = [&](int node) {
    return natural_panel_width(tree.nodes[node].aspect, g.panel_height, g.content_width());
  };
  // length[k − 1]: the length of the comic of k panels.
  std::vector<double> length{width(tree.root)};
  for (const int node : order) {
    const SnapshotNode& n = tree.nodes[node];
    length.push_back(length.back() - width(node) + width(n.children[0]) + g.gutter +
                     width(n.children[1]));
  }
  int fitting = 0;  // panels of the longest comic within the target; 0: none
  for (std::size_t k = 1; k <= length.size(); ++k)
    if (length[k - 1] <= target) fitting = static_cast<int>(k);
  int panels = std::max(fitting, 1);  // no comic within the target: the root
  if (fitting > 0 && fitting < static_cast<int>(length.size())) {
    const double short_by = target - length[fitting - 1];
    const double over_by = length[fitting] - target;
    if (over_by < short_by) panels = fitting + 1;
  }
  return cut_after_expansions(tree, order, panels - 1);
}

PageLayout plan_timebar(const SnapshotTree& tree, const PageGeometry& g, double bar_width) {
  const TimebarComic comic = fit_timebar(tree, bar_width, g.panel_height);
  PageLayout layout;
  layout.geometry = g;
  RowLayout row = place_row(tree, comic.cut.nodes, comic.natural_widths, comic.widths,
                            content_top(g), bar_width, 0.0, g);
  layout.pages.push_back({{std::move(row)}});
  return layout;
}

}  // namespace

int rows_per_page(const PageGeometry& g) {
  if (g.rows_per_page > 0) return g.rows_per_page;
  const double band = g.panel_height + g.caption_height;
  if (!(band > 0) || g.content_height() < band) return 0;
  // n rows take n bands and n − 1 row gutters.
  return static_cast<int>(std::floor((g.content_height() + g.row_gutter) / row_pitch(g)));
}

std::string plan_mode_name(PlanRequest::Mode mode) {
  switch (mode) {
    case PlanRequest::Mode::kDefault:
      return "default";
    case PlanRequest::Mode::kPanels:
      return "panels";
    case PlanRequest::Mode::kThreshold:
      return "threshold";
    case PlanRequest::Mode::kFit:
      return "fit";
    case PlanRequest::Mode::kTimebar:
      return "timebar";
    case PlanRequest::Mode::kCut:
      return "cut";
  }
  return "default";
}

void check_plan_request(const PageGeometry& geometry, const PlanRequest& request) {
  using Mode = PlanRequest::Mode;
  if (request.mode == Mode::kPanels && request.panels < 1)
    throw RequestError("panels", std::to_string(request.panels), "a comic has 1 panel or more");
  if (request.mode == Mode::kCut && request.cut.empty())
    throw RequestError("cut", "a comic has 1 panel or more: give its frame ranges");
  if (request.mode == Mode::kThreshold && !std::isfinite(request.threshold)) {
    throw RequestError("threshold", number_text(request.threshold),
                       "the complexity threshold must be a finite number");
  }
  if (request.mode == Mode::kTimebar) {
    const std::string bar = points_text(request.timebar_width);
    if (!(request.timebar_width > 0) || !std::isfinite(request.timebar_width))
      throw RequestError("timebar_width", bar, "the time bar must be longer than 0");
  }
  const bool cut_given = request.mode != Mode::kFit && request.mode != Mode::kTimebar;
  if (!request.preferred_frames.empty() && !cut_given) {
    throw RequestError("preferred_frames", plan_mode_name(request.mode),
                       "preferred cut points refine a given comic: not with fit or timebar");
  }
  if (!request.only_panels.empty() && !cut_given) {
    throw RequestError("panels_only", plan_mode_name(request.mode),
                       "a choice of panels is of a given comic: not with fit or timebar");
  }
  // The request's own values first: a strip page made for a bar of 0 has no room.
  if (const std::string problem = page_geometry_problem(geometry); !problem.empty())
    throw RequestError("page", problem);
  if (request.mode == Mode::kTimebar) {
    const std::string bar = points_text(request.timebar_width);
    // Within rounding of the content width (a strip page made for the bar),
    // the bar keeps its width.
    if (request.timebar_width > geometry.content_width() * (1 + kContentWidthRounding)) {
      throw RequestError("timebar_width", bar,
                         "the time bar is longer than the page is wide inside its margins (" +
                             points_text(geometry.content_width()) + ")");
    }
  }
}

namespace {

// The plan at the fixed panel height of `g` (the planner of the header's
// modes but kTimebar), `cut` given or (nullopt, kFit) chosen for the page.
PageLayout plan_at_height(const SnapshotTree& tree, const PageGeometry& g,
                          const PlanRequest& request, const std::optional<Cut>& given,
                          bool exact_rows = false, int max_rows = 0, bool full_pages = false) {
  using Mode = PlanRequest::Mode;
  const int per_page = rows_per_page(g);
  PageLayout layout;
  layout.geometry = g;
  layout.mode = plan_mode_name(request.mode);
  const Cut cut = given ? *given : fit_window(tree, g, per_page);
  const std::vector<double> natural = natural_widths_of(tree, cut, g);
  const int panels = cut.panel_count();
  RowBreaks breaks;
  std::vector<int> rows_on_page;
  if (request.mode == Mode::kFit) {
    // §6.3: exactly the page's rows. Only when even the comic of every leaf is
    // too short to fill them (a short motion on a large page) would that
    // leave rows of one panel each; it then takes the best count of at most R
    // (among rows justifiable within kMinRowScale). The breaks are the §6.3
    // optimum for that many rows, so row_cost is that optimum.
    int rows = std::min(per_page, panels);
    const double length =
        std::accumulate(natural.begin(), natural.end(), 0.0) + g.gutter * (panels - rows);
    if (!exact_rows && panels == tree.leaf_count() && length < rows * g.content_width()) {
      const RowBreaks free =
          wrap_rows_any_count(natural, g.gutter, g.content_width(), rows, kMinRowScale);
      if (std::isfinite(free.cost)) rows = static_cast<int>(free.row_starts.size());
    }
    breaks = wrap_rows(natural, g.gutter, g.content_width(), rows);
    rows_on_page = {rows};
  } else {
    // Every panel fits a row alone (natural_panel_width), so rows within the
    // shrink bound always exist (with max_rows, they may not: the cost is
    // then infinite).
    const int rows = max_rows > 0 ? std::min(panels, max_rows) : panels;
    breaks = wrap_rows_any_count(natural, g.gutter, g.content_width(), rows, kMinRowScale);
    rows_on_page = spread_rows(static_cast<int>(breaks.row_starts.size()), per_page, full_pages);
  }
  layout.row_cost = breaks.cost;
  layout.pages = paginate(place_rows(tree, cut, natural, breaks, g), rows_on_page, g);
  return layout;
}

// Numbers the panels in order: `numbers` where given, else 1, 2, ...
void number_panels(PageLayout& layout, const std::vector<int>& numbers) {
  std::size_t k = 0;
  for (PageLayoutPage& page : layout.pages)
    for (RowLayout& row : page.rows)
      for (PanelPlacement& panel : row.panels) {
        panel.number = k < numbers.size() ? numbers[k] : static_cast<int>(k) + 1;
        ++k;
      }
}

// The panel heights tried between the geometry's least and largest, a
// kPanelHeightStep apart, ascending, the largest included; only those of
// which a row fits the page (a layout's largest panels on a smaller --page).
std::vector<double> candidate_heights(const PageGeometry& g) {
  std::vector<double> heights;
  const auto fits = [&](double h) {
    PageGeometry at = g;
    at.panel_height = h;
    at.panel_height_max = 0;
    return rows_per_page(at) > 0 && page_geometry_problem(at).empty();
  };
  for (double h = g.panel_height; h < g.panel_height_max - 1e-9; h += kPanelHeightStep)
    if (fits(h)) heights.push_back(h);
  if (fits(g.panel_height_max)) heights.push_back(g.panel_height_max);
  if (heights.empty()) heights.push_back(g.panel_height);  // checked by check_plan_request
  return heights;
}

}  // namespace

double page_fill(const PageLayoutPage& page, const PageGeometry& g) {
  double area = 0;
  for (const RowLayout& row : page.rows)
    for (const PanelPlacement& p : row.panels) area += p.panel.w * p.panel.h;
  return area / (g.content_width() * g.content_height());
}

PageLayout plan_pages(const SnapshotTree& tree, const PageGeometry& geometry,
                      const PlanRequest& request) {
  check_plan_request(geometry, request);
  assert(tree.root >= 0);
  const PageGeometry& g = geometry;
  using Mode = PlanRequest::Mode;

  if (request.mode == Mode::kTimebar) {
    PageLayout layout = plan_timebar(tree, g, request.timebar_width);
    layout.mode = plan_mode_name(request.mode);
    number_panels(layout, {});
    return layout;
  }

  std::optional<Cut> cut;
  switch (request.mode) {
    case Mode::kPanels:
      if (request.panels > tree.leaf_count()) {
        throw RequestError("panels", std::to_string(request.panels),
                           "the motion's snapshot tree has " + std::to_string(tree.leaf_count()) +
                               " leaves, so 1 to " + std::to_string(tree.leaf_count()) + " panels");
      }
      cut = cut_with_panels(tree, request.panels);
      break;
    case Mode::kThreshold:
      cut = cut_by_threshold(tree, request.threshold);
      break;
    case Mode::kDefault:
      cut = cut_by_threshold(tree, kDefaultComplexityThreshold);
      break;
    case Mode::kCut:
      cut = cut_of_ranges(tree, request.cut);
      break;
    case Mode::kFit:
    case Mode::kTimebar:
      break;  // kFit: chosen per height; kTimebar: handled above
  }
  if (cut && !request.preferred_frames.empty())
    cut =
        cut_at_preferred_frames(tree, *cut, request.preferred_frames, request.preferred_tolerance);
  if (cut && !request.only_panels.empty()) {
    Cut chosen;
    for (const int number : request.only_panels) {
      if (number < 1 || number > cut->panel_count()) {
        throw RequestError("panels_only", std::to_string(number),
                           "the comic has " + std::to_string(cut->panel_count()) +
                               " panels, numbered 1 to " + std::to_string(cut->panel_count()));
      }
      chosen.nodes.push_back(cut->nodes[static_cast<std::size_t>(number - 1)]);
    }
    cut = std::move(chosen);
  }
  if (!g.panel_height_varies()) {
    PageLayout layout = plan_at_height(tree, g, request, cut);
    number_panels(layout, request.only_panels);
    return layout;
  }
  // Where the height varies the pages are full: rows fill every page but the last.

  // Pages that are full: the panel height between the geometry's least and
  // largest that fills the pages best.
  PageGeometry at = g;
  at.panel_height_max = 0;
  const std::vector<double> heights = candidate_heights(g);
  if (request.mode == Mode::kFit) {
    // §6.3 at every height (its comic and the exact row breaks; where even
    // the comic of every leaf is shorter than the page's rows, both of §6.3's
    // wrappings: exactly R rows, and the best count of at most R), then the
    // lowest height whose page its panels fill well (kFitWellFilled, or
    // within kFitFillSlack of the fullest where no height does): big panels
    // where a short motion needs them to fill the page, and no fewer panels
    // than needed where smaller ones fill it well.
    std::vector<std::pair<PageLayout, double>> plans;  // ascending heights
    double fullest = 0;
    for (const double h : heights) {
      at.panel_height = h;
      for (const bool exact : {false, true}) {
        PageLayout layout = plan_at_height(tree, at, request, std::nullopt, exact);
        const double fill = page_fill(layout.pages.front(), at);
        fullest = std::max(fullest, fill);
        plans.emplace_back(std::move(layout), fill);
      }
    }
    const double enough = std::min(kFitWellFilled, fullest - kFitFillSlack);
    PageLayout best;
    double best_fill = -1;
    for (auto& [layout, fill] : plans) {
      if (fill < enough) continue;
      // The first (lowest) height within the slack; at that height the fuller wrapping.
      if (best_fill < 0 || (layout.geometry.panel_height == best.geometry.panel_height &&
                            fill > best_fill + kFillTolerance)) {
        best = std::move(layout);
        best_fill = fill;
      } else {
        break;
      }
    }
    best.geometry.panel_height_max = g.panel_height_max;
    number_panels(best, {});
    return best;
  }
  // A given comic: the height at which its panels cover the most of its
  // pages, among those that keep it on as few pages as the least height
  // does; the lower height on ties.
  const auto area = [&](const PageLayout& layout) {
    double sum = 0;
    for (const PageLayoutPage& page : layout.pages) sum += page_fill(page, at);
    return sum;
  };
  at.panel_height = heights.front();
  PageLayout best = plan_at_height(tree, at, request, cut, false, 0, true);
  const std::size_t pages = best.pages.size();
  double best_area = area(best);
  for (std::size_t k = 1; k < heights.size(); ++k) {
    at.panel_height = heights[k];
    // At most the rows those pages hold at this height.
    const int rows = static_cast<int>(pages) * rows_per_page(at);
    PageLayout layout = plan_at_height(tree, at, request, cut, false, rows, true);
    if (!std::isfinite(layout.row_cost) || layout.pages.size() > pages) continue;
    const double covered = area(layout);
    if (covered > best_area + kFillTolerance) best = std::move(layout), best_area = covered;
  }
  best.geometry.panel_height_max = g.panel_height_max;
  number_panels(best, request.only_panels);
  return best;
}

std::string page_layout_json(const PageLayout& layout) {
  using Json = nlohmann::ordered_json;
  const PageGeometry& g = layout.geometry;
  Json plan;
  plan["page"] = {{"width", g.width},
                  {"height", g.height},
                  {"margins", {g.margin_top, g.margin_right, g.margin_bottom, g.margin_left}},
                  {"gutter", g.gutter}};
  plan["mode"] = layout.mode;
  Json pages = Json::array();
  for (const PageLayoutPage& page : layout.pages) {
    Json rows = Json::array();
    for (const RowLayout& row : page.rows) {
      Json panels = Json::array();
      for (const PanelPlacement& p : row.panels) {
        panels.push_back({{"node", p.node},
                          {"first", p.frames.first},
                          {"last", p.frames.last},
                          {"x", p.panel.x},
                          {"y", p.panel.y},
                          {"w", p.panel.w},
                          {"h", p.panel.h},
                          {"natural_w", p.natural_width}});
      }
      rows.push_back({{"y", row.y},
                      {"height", row.height},
                      {"width", row.width},
                      {"panels", std::move(panels)}});
    }
    pages.push_back({{"rows", std::move(rows)}});
  }
  plan["pages"] = std::move(pages);
  if (layout.mode == "fit") plan["row_cost"] = layout.row_cost;
  // Names from files may hold invalid UTF-8: written as U+FFFD.
  return plan.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

}  // namespace dyncomic
