#include "dyncomic/document/timebar_document.h"

#include <gtest/gtest.h>

#include "dyncomic/compose/page_planner.h"
#include "dyncomic/layout/resources.h"
#include "dyncomic/tree/tree_builder.h"

#include "support/example_tree.h"
#include "support/shared_data.h"

namespace dyncomic {
namespace {

PageLayout plan_timebar(const SnapshotTree& tree, const PageGeometry& page, double bar) {
  PlanRequest request;
  request.mode = PlanRequest::Mode::kTimebar;
  request.timebar_width = bar;
  return plan_pages(tree, page, request);
}

std::vector<FrameRange> panel_frames(const PageLayout& plan) {
  std::vector<FrameRange> frames;
  for (const PanelPlacement& p : plan.pages.at(0).rows.at(0).panels) frames.push_back(p.frames);
  return frames;
}

// The figure of `dyncomic timebar`: the page is the bar plus 3 mm all round,
// with a title line when titled.
TEST(TimebarFigure, PageIsTheBarAndItsBands) {
  const double width = 180 * kPointsPerMillimetre, height = 25 * kPointsPerMillimetre;
  const Layout plain = timebar_figure_layout(width, height, false);
  EXPECT_DOUBLE_EQ(plain.geometry.width, width);
  EXPECT_NEAR(plain.geometry.content_width(), timebar_figure_bar(width), 1e-9);
  EXPECT_NEAR(plain.geometry.height, 2 * kTimebarMargin + height + time_axis_band_height(), 1e-9);
  const Layout titled = timebar_figure_layout(width, height, true);
  EXPECT_NEAR(titled.geometry.height - plain.geometry.height, kTimebarTitleHeight, 1e-9);
  EXPECT_EQ(page_geometry_problem(titled.geometry), "");
  EXPECT_THROW(timebar_figure_layout(2 * kTimebarMargin, height, false), RequestError);
}

// One time bar for both commands: `comic --timebar` on a layout whose panels
// are as high as the figure's plans and draws the same panels as `dyncomic
// timebar`, and both documents have the same time axis.
TEST(TimebarDocument, TheComicModeAndTheFigureAreOneTimeBar) {
  const testing::ExampleTree& e = testing::example_tree();
  const double width = 180 * kPointsPerMillimetre, height = 25 * kPointsPerMillimetre;
  const Layout figure = timebar_figure_layout(width, height, true);
  const double bar = timebar_figure_bar(width);
  const PageLayout figure_plan = plan_timebar(e.tree, figure.geometry, bar);

  Layout layout = load_layout("a4-storyboard", testing::project_data_dirs());
  layout.geometry.panel_height = height;
  const PageGeometry strip = timebar_page(layout.geometry, bar, /*fit_to_bar=*/true);
  EXPECT_EQ(page_geometry_problem(strip), "");
  const PageLayout comic_plan = plan_timebar(e.tree, strip, bar);
  EXPECT_EQ(panel_frames(comic_plan), panel_frames(figure_plan));

  const ComicSection figure_section{&e.poses, &e.body.body, &e.tree, &figure_plan, ""};
  const ComicSection comic_section{&e.poses, &e.body.body, &e.tree, &comic_plan, ""};
  Layout strip_layout = layout;
  strip_layout.geometry = strip;
  const ComicDocument a = make_timebar_document(figure_section, figure, "Walk", true);
  const ComicDocument b = make_timebar_document(comic_section, strip_layout, "Walk", false);
  ASSERT_EQ(a.pages.size(), 1u);
  ASSERT_EQ(b.pages.size(), 1u);
  ASSERT_TRUE(a.pages[0].axis && b.pages[0].axis);
  EXPECT_TRUE(a.pages[0].title);
  EXPECT_FALSE(b.pages[0].title);  // the layout's header shows {title}
  EXPECT_EQ(b.pages[0].header.parts[0], "Walk");
  const TimeAxis& x = *a.pages[0].axis;
  const TimeAxis& y = *b.pages[0].axis;
  EXPECT_DOUBLE_EQ(x.width, y.width);
  ASSERT_EQ(x.ticks.size(), y.ticks.size());
  for (std::size_t i = 0; i < x.ticks.size(); ++i)
    EXPECT_EQ(x.ticks[i].label.text, y.ticks[i].label.text);
  EXPECT_EQ(a.pages[0].panels.size(), b.pages[0].panels.size());
}

// The axis tiles the bar: a link per panel onto its own frames, boundaries
// at both ends and between panels, ticks inside the bar, the last labelled
// with its unit.
TEST(TimebarDocument, TheAxisTilesTheBar) {
  const testing::ExampleTree& e = testing::example_tree();
  const Layout figure = timebar_figure_layout(200 * kPointsPerMillimetre, 70, false);
  const double bar = timebar_figure_bar(200 * kPointsPerMillimetre);
  const PageLayout plan = plan_timebar(e.tree, figure.geometry, bar);
  const ComicSection section{&e.poses, &e.body.body, &e.tree, &plan, ""};
  const ComicDocument document = make_timebar_document(section, figure, "", true);
  const DocumentPage& page = document.pages.at(0);
  EXPECT_FALSE(page.title);  // no title, no title line
  ASSERT_TRUE(page.axis);
  const TimeAxis& axis = *page.axis;
  EXPECT_DOUBLE_EQ(axis.x, kTimebarMargin);
  EXPECT_DOUBLE_EQ(axis.width, bar);
  ASSERT_EQ(axis.links.size(), page.panels.size());
  ASSERT_EQ(axis.boundaries.size(), page.panels.size() + 1);
  EXPECT_DOUBLE_EQ(axis.boundaries.front(), axis.x);
  EXPECT_DOUBLE_EQ(axis.boundaries.back(), axis.x + axis.width);
  for (std::size_t i = 0; i < axis.links.size(); ++i) {
    EXPECT_DOUBLE_EQ(axis.links[i].first, axis.boundaries[i]);
    EXPECT_DOUBLE_EQ(axis.links[i].last, axis.boundaries[i + 1]);
    EXPECT_DOUBLE_EQ(axis.links[i].top, page.panels[i].panel.y + page.panels[i].panel.h);
    EXPECT_LT(axis.links[i].top, axis.y);
  }
  ASSERT_GE(axis.ticks.size(), 2u);
  for (const TimeAxis::Tick& tick : axis.ticks) {
    EXPECT_GE(tick.x, axis.x - 1e-9);
    EXPECT_LE(tick.x, axis.x + axis.width + 1e-9);
    EXPECT_GT(tick.label.box.y, axis.y);
  }
  EXPECT_EQ(axis.ticks.front().label.text, "0");
  EXPECT_TRUE(axis.ticks.back().label.text.ends_with(" s")) << axis.ticks.back().label.text;
  EXPECT_LE(axis.ticks.back().label.box.y + axis.ticks.back().label.box.h,
            document.height - kTimebarMargin + 1e-9);
}

}  // namespace
}  // namespace dyncomic
