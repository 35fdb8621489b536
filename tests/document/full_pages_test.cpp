// Pages that are full (docs/composition.md, "Panel height"): on the
// storyboard layouts the planner chooses the panel height so that the comic
// fills its pages. Measured on the plans of every motion under
// ../shared/data (bench/snapshot/picture_report prints the distribution).
#include <algorithm>
#include <filesystem>

#include <gtest/gtest.h>

#include "dyncomic/compose/page_planner.h"
#include "dyncomic/document/floor_map.h"
#include "dyncomic/layout/resources.h"
#include "dyncomic/tree/tree_builder.h"

#include "support/motion_files.h"
#include "support/shared_data.h"

namespace dyncomic {
namespace {

// The share of the content area panels must cover (the 55%).
constexpr double kMinFill = 0.55;

int panel_count(const PageLayout& plan) {
  int count = 0;
  for (const auto& page : plan.pages)
    for (const auto& row : page.rows) count += static_cast<int>(row.panels.size());
  return count;
}

TEST(FullPages, StoryboardPagesAreFullOnEveryMotion) {
  DYNCOMIC_REQUIRE_SHARED_DATA();
  const Layout layouts[] = {load_layout("a4-storyboard", testing::project_data_dirs()),
                            load_layout("letter-landscape", testing::project_data_dirs())};
  int fit_pages = 0, full_pages = 0;
  double single_page = 0;
  int singles = 0;
  for (const auto& path : testing::shared_bvh_files()) {
    SCOPED_TRACE(path.filename().string());
    const Poses poses = testing::load_poses(path);
    const BodyAnalysis body = analyze_body(poses);
    const SnapshotTree tree = build_snapshot_tree(poses, body);
    for (const Layout& layout : layouts) {
      SCOPED_TRACE(layout.name);
      const PageGeometry& g = layout.geometry;
      ASSERT_TRUE(g.panel_height_varies());
      // As the command plans: with the floor map's header where one is
      // shown; the fill is of the layout's own content area.
      const bool map = shows_floor_map(FloorMapMode::kAuto, layout, poses, body.body,
                                       tree.nodes[tree.root].snapshot);
      const PageGeometry planned = map ? geometry_with_floor_map(g, layout) : g;
      const PageLayout comic = plan_pages(tree, planned, {});
      for (std::size_t p = 0; p + 1 < comic.pages.size(); ++p) {
        ++full_pages;
        EXPECT_GE(page_fill(comic.pages[p], g), kMinFill) << "page " << p + 1;
      }
      if (comic.pages.size() == 1) single_page += page_fill(comic.pages[0], g), ++singles;
      PlanRequest fit;
      fit.mode = PlanRequest::Mode::kFit;
      const PageLayout fitted = plan_pages(tree, planned, fit);
      ASSERT_EQ(fitted.pages.size(), 1u);
      if (panel_count(fitted) < 3) continue;
      ++fit_pages;
      EXPECT_GE(page_fill(fitted.pages[0], g), kMinFill);
      // Panel heights within the layout's bounds.
      for (const auto& row : fitted.pages[0].rows) {
        EXPECT_GE(row.height, g.panel_height - 1e-9);
        EXPECT_LE(row.height, g.panel_height_max + 1e-9);
      }
    }
  }
  EXPECT_GT(fit_pages, 250);
  EXPECT_GT(full_pages, 0);  // long enough motions: some comics have several pages
  // The default comic of a short motion (one page) uses bigger panels rather
  // than a third of a page: on average it fills over half of it.
  ASSERT_GT(singles, 300);
  EXPECT_GT(single_page / singles, 0.5);
}

TEST(FullPages, TheFigureStripKeepsItsHeight) {
  DYNCOMIC_REQUIRE_SHARED_DATA();
  const Layout strip = load_layout("figure-strip", testing::project_data_dirs());
  EXPECT_FALSE(strip.geometry.panel_height_varies());
  const Poses poses = testing::load_poses(testing::shared_data_dir() /
                                          "bandai-1/data/dataset-1_walk_normal_001.bvh");
  const SnapshotTree tree = build_snapshot_tree(poses, analyze_body(poses));
  for (const auto& page : plan_pages(tree, strip.geometry, {}).pages)
    for (const auto& row : page.rows) EXPECT_DOUBLE_EQ(row.height, strip.geometry.panel_height);
}

}  // namespace
}  // namespace dyncomic
