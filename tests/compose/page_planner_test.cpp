#include "dyncomic/compose/page_planner.h"

#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "dyncomic/common/error.h"
#include "dyncomic/compose/complexity_cuts.h"
#include "dyncomic/compose/panel_width.h"
#include "dyncomic/compose/row_wrapping.h"

#include "brute_force.h"
#include "layout_checks.h"
#include "synthetic_tree.h"

namespace dyncomic {
namespace {

using testing::expect_valid_layout;
using testing::panels_in_order;
using testing::random_tree;
using testing::tree_from_merges;
using testing::walk_tree;
using Mode = PlanRequest::Mode;

PlanRequest panels(int n) { return {.mode = Mode::kPanels, .panels = n}; }
PlanRequest fit() { return {.mode = Mode::kFit}; }

int panel_count(const PageLayout& layout) {
  return static_cast<int>(panels_in_order(layout).size());
}

// A page that holds exactly `rows` rows at the default panel height.
PageGeometry page_of_rows(int rows, double width = 595.276) {
  PageGeometry g;
  g.width = width;
  g.height = g.margin_top + g.margin_bottom + rows * (g.panel_height + g.caption_height) +
             (rows - 1) * g.row_gutter + 1;
  return g;
}

// The natural widths and the row break positions of one page, as planned.
struct PageRows {
  std::vector<double> natural;
  std::vector<int> starts;
  double cost = 0;
};
PageRows page_rows(const PageLayoutPage& page, double row_width, double gutter) {
  PageRows result;
  for (const RowLayout& row : page.rows) {
    result.starts.push_back(static_cast<int>(result.natural.size()));
    for (const PanelPlacement& panel : row.panels) result.natural.push_back(panel.natural_width);
  }
  result.cost = row_breaks_cost(result.natural, gutter, row_width, result.starts);
  return result;
}

TEST(PagePlanner, RowsPerPageCountsPanelCaptionAndGutterBands) {
  PageGeometry g;  // A4: 841.89 − 72 = 769.89 pt high inside the margins
  // Each row: 110 panel + 14 caption; 10 between rows: 6 rows take 6 × 124 + 50 = 794.
  EXPECT_EQ(rows_per_page(g), 5);
  EXPECT_EQ(rows_per_page(page_of_rows(1)), 1);
  EXPECT_EQ(rows_per_page(page_of_rows(7)), 7);
  g.rows_per_page = 3;
  EXPECT_EQ(rows_per_page(g), 3);
  g.rows_per_page = 0;
  g.height = 100;
  EXPECT_EQ(rows_per_page(g), 0);
}

TEST(PagePlanner, GeometryProblemsAreNamed) {
  PageGeometry g;
  EXPECT_EQ(page_geometry_problem(g), "");
  const struct {
    const char* name;
    void (*change)(PageGeometry&);
    const char* problem;
  } cases[] = {
      {"negative gutter", [](PageGeometry& p) { p.gutter = -1; },
       "the gutter must be a length of 0 or more"},
      {"no panel height", [](PageGeometry& p) { p.panel_height = 0; },
       "the panel height must be more than 0"},
      {"margins too wide", [](PageGeometry& p) { p.margin_left = p.margin_right = 300; },
       "the margins (600 pt) leave no room across a page 595.276 pt wide"},
      {"page too low", [](PageGeometry& p) { p.height = 150; },
       "a page 150 pt high leaves 78 pt inside its margins, header and footer: less than one "
       "row of panel and caption (124 pt)"},
      {"too many rows", [](PageGeometry& p) { p.rows_per_page = 9; },
       "9 rows per page need 1196 pt but the page has 769.89 pt inside its margins"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    PageGeometry changed;
    c.change(changed);
    EXPECT_EQ(page_geometry_problem(changed), c.problem);
    std::mt19937 rng(1);
    EXPECT_THROW(plan_pages(random_tree(rng, {}), changed, fit()), RequestError);
  }
}

TEST(PagePlanner, PanelsModeGivesExactlyNPanelsForEveryN) {
  std::mt19937 rng(68);
  for (const bool grows : {true, false}) {
    const SnapshotTree tree = random_tree(rng, {.leaves = 90, .complexity_grows_upwards = grows});
    for (int n = 1; n <= tree.leaf_count(); ++n) {
      SCOPED_TRACE("panels " + std::to_string(n));
      const PageLayout layout = plan_pages(tree, PageGeometry{}, panels(n));
      EXPECT_EQ(layout.mode, "panels");
      EXPECT_EQ(panel_count(layout), n);
      expect_valid_layout(tree, layout);
      if (::testing::Test::HasFailure()) return;
    }
    EXPECT_THROW(plan_pages(tree, PageGeometry{}, panels(0)), RequestError);
    EXPECT_THROW(plan_pages(tree, PageGeometry{}, panels(tree.leaf_count() + 1)), RequestError);
  }
}

TEST(PagePlanner, LongComicsSpreadOverPagesWithOptimalRowsOnEach) {
  std::mt19937 rng(69);
  for (int trial = 0; trial < 20; ++trial) {
    const SnapshotTree tree = random_tree(rng, {.leaves = 60 + 20 * trial});
    const PageGeometry g;
    const PageLayout layout = plan_pages(tree, g, panels(tree.leaf_count()));
    SCOPED_TRACE("trial " + std::to_string(trial) + ": " + std::to_string(layout.pages.size()) +
                 " pages");
    expect_valid_layout(tree, layout);
    EXPECT_EQ(panel_count(layout), tree.leaf_count());
    // As few pages as hold the rows, with the rows spread evenly.
    std::size_t rows = 0, fewest = 1000, most = 0;
    for (const PageLayoutPage& page : layout.pages) {
      rows += page.rows.size();
      fewest = std::min(fewest, page.rows.size());
      most = std::max(most, page.rows.size());
    }
    const std::size_t per_page = rows_per_page(g);
    EXPECT_EQ(layout.pages.size(), (rows + per_page - 1) / per_page);
    EXPECT_LE(most, per_page);
    EXPECT_LE(most - fewest, 1u) << "a page is left nearly empty";
    // The row count is the best of all, and each page's breaks are the
    // optimum for its own panels in its number of rows.
    std::vector<double> natural;
    for (const PanelPlacement& p : panels_in_order(layout)) natural.push_back(p.natural_width);
    EXPECT_EQ(
        wrap_rows_any_count(natural, g.gutter, g.content_width(), tree.leaf_count(), kMinRowScale)
            .row_starts.size(),
        rows);
    double total = 0;
    for (const PageLayoutPage& page : layout.pages) {
      const PageRows planned = page_rows(page, g.content_width(), g.gutter);
      const RowBreaks best = wrap_rows(planned.natural, g.gutter, g.content_width(),
                                       static_cast<int>(page.rows.size()), kMinRowScale);
      EXPECT_NEAR(planned.cost, best.cost, 1e-9 * std::max(1.0, best.cost));
      total += planned.cost;
    }
    EXPECT_NEAR(layout.row_cost, total, 1e-9 * total);
  }
}

TEST(PagePlanner, RowsArePlacedDownThePageBelowTheHeader) {
  std::mt19937 rng(70);
  const SnapshotTree tree = random_tree(rng, {.leaves = 40});
  PageGeometry g;
  g.header_height = 20;
  g.footer_height = 15;
  const PageLayout layout = plan_pages(tree, g, panels(40));
  expect_valid_layout(tree, layout);
  for (const PageLayoutPage& page : layout.pages)
    for (std::size_t r = 0; r < page.rows.size(); ++r)
      EXPECT_DOUBLE_EQ(page.rows[r].y, g.margin_top + g.header_height +
                                           static_cast<double>(r) *
                                               (g.panel_height + g.caption_height + g.row_gutter));
}

TEST(PagePlanner, FitFillsOnePageAndItsRowCostIsTheBruteForceOptimum) {
  std::mt19937 rng(71);
  int brute_forced = 0, short_motions = 0;
  for (int trial = 0; trial < 100; ++trial) {
    const SnapshotTree tree = random_tree(rng, {.leaves = 2 + trial});
    const PageGeometry g = page_of_rows(1 + trial % 6, 300 + 5 * trial);
    SCOPED_TRACE("trial " + std::to_string(trial));
    const PageLayout layout = plan_pages(tree, g, fit());
    EXPECT_EQ(layout.mode, "fit");
    expect_valid_layout(tree, layout);
    ASSERT_EQ(layout.pages.size(), 1u);
    const int panels_shown = panel_count(layout);
    const int rows = static_cast<int>(layout.pages[0].rows.size());
    EXPECT_LE(rows, std::min(rows_per_page(g), panels_shown));
    // Every row of the page is used unless even the comic of all leaves is too short.
    if (panels_shown < tree.leaf_count()) {
      EXPECT_EQ(rows, std::min(rows_per_page(g), panels_shown));
    } else if (rows < std::min(rows_per_page(g), panels_shown)) {
      ++short_motions;
    }
    // The comic is one of the §6.1 sequence.
    std::vector<int> nodes;
    for (const PanelPlacement& p : panels_in_order(layout)) nodes.push_back(p.node);
    EXPECT_EQ(cut_with_panels(tree, panels_shown).nodes, nodes);
    // row_cost is the optimum of exactly these rows over the plan's natural widths.
    const PageRows planned = page_rows(layout.pages[0], g.content_width(), g.gutter);
    EXPECT_NEAR(layout.row_cost, planned.cost, 1e-9 * std::max(1.0, planned.cost));
    EXPECT_NEAR(layout.row_cost, wrap_rows(planned.natural, g.gutter, g.content_width(), rows).cost,
                1e-9 * std::max(1.0, layout.row_cost));
    if (planned.natural.size() <= 14) {
      EXPECT_NEAR(layout.row_cost,
                  testing::brute_force_cost(planned.natural, g.gutter, g.content_width(), rows),
                  1e-9 * std::max(1.0, layout.row_cost));
      ++brute_forced;
    }
  }
  EXPECT_GT(brute_forced, 50);
  EXPECT_LT(short_motions, 10);
}

TEST(PagePlanner, FitOnALargerPageNeverGivesFewerPanels) {
  std::mt19937 rng(72);
  for (int trial = 0; trial < 6; ++trial) {
    const SnapshotTree tree = random_tree(rng, {.leaves = 40 + 30 * trial, .wide_chance = 0.2});
    SCOPED_TRACE("trial " + std::to_string(trial));
    // counts[w][h] on a grid of page widths and heights.
    std::vector<std::vector<int>> counts;
    for (double width = 250; width <= 1300; width += 35) {
      counts.emplace_back();
      for (double height = 200; height <= 1800; height += 40) {
        PageGeometry g;
        g.width = width;
        g.height = height;
        counts.back().push_back(panel_count(plan_pages(tree, g, fit())));
      }
    }
    for (std::size_t w = 0; w < counts.size(); ++w) {
      for (std::size_t h = 0; h < counts[w].size(); ++h) {
        if (w > 0) {
          EXPECT_GE(counts[w][h], counts[w - 1][h]) << "wider page, w " << w << " h " << h;
        }
        if (h > 0) {
          EXPECT_GE(counts[w][h], counts[w][h - 1]) << "taller page, w " << w << " h " << h;
        }
      }
    }
    EXPECT_GT(counts.back().back(), counts.front().front());
  }
}

TEST(PagePlanner, OneRowPageGivesTheRootOrANearRootCut) {
  const SnapshotTree tree = walk_tree();
  const struct {
    double page_width;
    std::vector<int> nodes;
  } cases[] = {
      // Content 523 pt: the root (440) falls 83 short; its halves (2 × 330 + 8) overshoot by 145.
      {595.276, {14}},
      // Content 700 pt: the root falls 260 short, the halves 32 short, the next comic
      // (198 + 198 + 330 + 2 × 8 = 742) 42 over.
      {772, {12, 13}},
      // Content 250 pt: the root is as wide as the row.
      {322, {14}},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.page_width);
    const PageLayout layout = plan_pages(tree, page_of_rows(1, c.page_width), fit());
    expect_valid_layout(tree, layout);
    std::vector<int> nodes;
    for (const PanelPlacement& p : panels_in_order(layout)) nodes.push_back(p.node);
    EXPECT_EQ(nodes, c.nodes);
  }
  // On random trees a one-row page shows at most what the row holds at its
  // narrowest, and the cut is the longest of the sequence within the row or the next.
  std::mt19937 rng(73);
  for (int trial = 0; trial < 100; ++trial) {
    const SnapshotTree random = random_tree(rng, {.leaves = 2 + trial});
    const PageGeometry g = page_of_rows(1);
    const int shown = panel_count(plan_pages(random, g, fit()));
    const double narrowest = g.panel_height * kMinPanelAspect;
    EXPECT_LE(shown, static_cast<int>((g.content_width() + g.gutter) / (narrowest + g.gutter)) + 1);
  }
}

TEST(PagePlanner, TimebarIsOneRowAsWideAsTheBar) {
  const SnapshotTree tree = walk_tree();
  const PageGeometry g;
  const PageLayout layout = plan_pages(tree, g, {.mode = Mode::kTimebar, .timebar_width = 500});
  EXPECT_EQ(layout.mode, "timebar");
  expect_valid_layout(tree, layout);
  ASSERT_EQ(layout.pages.size(), 1u);
  ASSERT_EQ(layout.pages[0].rows.size(), 1u);
  const RowLayout& row = layout.pages[0].rows[0];
  EXPECT_EQ(row.width, 500);
  // The panels abut: the bar is a ruler of the frames.
  double x = g.margin_left;
  for (const PanelPlacement& panel : row.panels) {
    EXPECT_DOUBLE_EQ(panel.panel.x, x);
    x += panel.panel.w;
  }
  EXPECT_NEAR(x, g.margin_left + 500, 1e-9);
  EXPECT_THROW(plan_pages(tree, g, {.mode = Mode::kTimebar, .timebar_width = 600}), RequestError);
  EXPECT_THROW(plan_pages(tree, g, {.mode = Mode::kTimebar, .timebar_width = 0}), RequestError);
}

TEST(PagePlanner, DefaultAndThresholdModesShowTheThresholdCut) {
  std::mt19937 rng(74);
  const SnapshotTree tree = random_tree(rng, {.leaves = 50, .complexity_grows_upwards = false});
  const PageLayout by_default = plan_pages(tree, PageGeometry{}, {});
  EXPECT_EQ(by_default.mode, "default");
  expect_valid_layout(tree, by_default);
  std::vector<int> nodes;
  for (const PanelPlacement& p : panels_in_order(by_default)) nodes.push_back(p.node);
  EXPECT_EQ(nodes, cut_by_threshold(tree, kDefaultComplexityThreshold).nodes);
  for (const double t : {-1.0, 0.2, 0.6, 0.95, 2.0}) {
    const PageLayout layout =
        plan_pages(tree, PageGeometry{}, {.mode = Mode::kThreshold, .threshold = t});
    EXPECT_EQ(layout.mode, "threshold");
    expect_valid_layout(tree, layout);
    EXPECT_EQ(panel_count(layout), cut_by_threshold(tree, t).panel_count());
  }
  // The threshold must be a finite number, here and on the command line.
  for (const double t : {NAN, INFINITY, -INFINITY}) {
    try {
      plan_pages(tree, PageGeometry{}, {.mode = Mode::kThreshold, .threshold = t});
      ADD_FAILURE() << "no error for " << t;
    } catch (const RequestError& e) {
      EXPECT_EQ(e.field(), "threshold");
    }
  }
}

TEST(PagePlanner, JsonHoldsExactlyTheSchema) {
  const SnapshotTree tree = walk_tree();
  PageGeometry g;
  g.margin_top = 30;
  g.margin_right = 20;
  g.margin_bottom = 40;
  g.margin_left = 25;
  const PageLayout layout = plan_pages(tree, g, fit());
  const std::string text = page_layout_json(layout);
  EXPECT_EQ(text, page_layout_json(plan_pages(tree, g, fit()))) << "not deterministic";
  const nlohmann::json plan = nlohmann::json::parse(text);
  const auto keys = [](const nlohmann::json& object) {
    std::vector<std::string> names;
    for (const auto& [key, value] : object.items()) names.push_back(key);
    return names;
  };
  EXPECT_EQ(keys(plan), (std::vector<std::string>{"mode", "page", "pages", "row_cost"}));
  EXPECT_EQ(keys(plan["page"]), (std::vector<std::string>{"gutter", "height", "margins", "width"}));
  EXPECT_EQ(plan["page"]["width"], g.width);
  EXPECT_EQ(plan["page"]["height"], g.height);
  EXPECT_EQ(plan["page"]["margins"], (std::vector<double>{30, 20, 40, 25}));
  EXPECT_EQ(plan["page"]["gutter"], g.gutter);
  EXPECT_EQ(plan["mode"], "fit");
  EXPECT_EQ(plan["row_cost"], layout.row_cost);
  ASSERT_EQ(plan["pages"].size(), layout.pages.size());
  for (std::size_t p = 0; p < layout.pages.size(); ++p) {
    const nlohmann::json& page = plan["pages"][p];
    EXPECT_EQ(keys(page), (std::vector<std::string>{"rows"}));
    ASSERT_EQ(page["rows"].size(), layout.pages[p].rows.size());
    for (std::size_t r = 0; r < layout.pages[p].rows.size(); ++r) {
      const RowLayout& row = layout.pages[p].rows[r];
      const nlohmann::json& json_row = page["rows"][r];
      EXPECT_EQ(keys(json_row), (std::vector<std::string>{"height", "panels", "width", "y"}));
      EXPECT_EQ(json_row["y"], row.y);
      EXPECT_EQ(json_row["height"], row.height);
      EXPECT_EQ(json_row["width"], row.width);
      ASSERT_EQ(json_row["panels"].size(), row.panels.size());
      for (std::size_t i = 0; i < row.panels.size(); ++i) {
        const PanelPlacement& panel = row.panels[i];
        const nlohmann::json& json_panel = json_row["panels"][i];
        EXPECT_EQ(keys(json_panel), (std::vector<std::string>{"first", "h", "last", "natural_w",
                                                              "node", "w", "x", "y"}));
        EXPECT_EQ(json_panel["node"], panel.node);
        EXPECT_EQ(json_panel["first"], panel.frames.first);
        EXPECT_EQ(json_panel["last"], panel.frames.last);
        EXPECT_EQ(json_panel["x"], panel.panel.x);  // doubles survive the round trip exactly
        EXPECT_EQ(json_panel["y"], panel.panel.y);
        EXPECT_EQ(json_panel["w"], panel.panel.w);
        EXPECT_EQ(json_panel["h"], panel.panel.h);
        EXPECT_EQ(json_panel["natural_w"], panel.natural_width);
      }
    }
  }
  // Only "fit" has a row cost.
  const nlohmann::json by_panels =
      nlohmann::json::parse(page_layout_json(plan_pages(tree, g, panels(3))));
  EXPECT_FALSE(by_panels.contains("row_cost"));
  EXPECT_EQ(by_panels["mode"], "panels");
}

}  // namespace
}  // namespace dyncomic
