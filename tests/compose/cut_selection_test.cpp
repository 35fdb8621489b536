// Preferred cut points and choices of panels (compose/cut_selection.h),
// on the hand-drawn walk tree (synthetic_tree.h: eight leaves of 100 frames).
#include "dyncomic/compose/cut_selection.h"

#include <gtest/gtest.h>

#include "dyncomic/common/error.h"
#include "dyncomic/compose/page_planner.h"

#include "synthetic_tree.h"

namespace dyncomic {
namespace {

TEST(PreferredFrames, SplitDownTheTreeToTheNearestBoundary) {
  const SnapshotTree tree = testing::walk_tree();
  const Cut whole{{14}};
  // Frame 205 is 5 frames from the boundary at 200 (leaf 2 starts there):
  // the root splits into 12 | 13, 12 into 8 | 9, and 9 starts at 200.
  EXPECT_EQ(cut_at_preferred_frames(tree, whole, std::vector<int>{205}, 10).nodes,
            (std::vector<int>{8, 9, 13}));
  // Beyond the tolerance nothing changes; at the comic's start neither.
  EXPECT_EQ(cut_at_preferred_frames(tree, whole, std::vector<int>{250}, 10).nodes,
            (std::vector<int>{14}));
  EXPECT_EQ(cut_at_preferred_frames(tree, whole, std::vector<int>{3}, 10).nodes,
            (std::vector<int>{14}));
  // A boundary the cut has already changes nothing; two cues split twice.
  EXPECT_EQ(cut_at_preferred_frames(tree, Cut{{12, 13}}, std::vector<int>{400}, 0).nodes,
            (std::vector<int>{12, 13}));
  const Cut two = cut_at_preferred_frames(tree, whole, std::vector<int>{100, 698}, 5);
  EXPECT_EQ(two.nodes, (std::vector<int>{0, 1, 9, 10, 6, 7}));
  std::string why;
  EXPECT_TRUE(testing::tiles_all_frames(tree, two, &why)) << why;
}

TEST(PanelSelection, ListsAndRanges) {
  EXPECT_EQ(parse_panel_selection("3,5-7"), (std::vector<int>{3, 5, 6, 7}));
  EXPECT_EQ(parse_panel_selection("7,1,3-3,2-4"), (std::vector<int>{1, 2, 3, 4, 7}));
  for (const char* bad : {"", "0", "3-", "-3", "a", "3,,4", "5-3", "1.5", "2 ,3"}) {
    try {
      parse_panel_selection(bad);
      ADD_FAILURE() << bad << ": no error";
    } catch (const RequestError& e) {
      EXPECT_EQ(e.field(), "panels_only") << bad;
    }
  }
}

TEST(PanelSelection, PlansOnlyTheChosenPanelsWithTheirNumbers) {
  const SnapshotTree tree = testing::walk_tree();
  PageGeometry g;
  PlanRequest request{.mode = PlanRequest::Mode::kPanels, .panels = 8};
  request.only_panels = {2, 5, 6};
  const PageLayout plan = plan_pages(tree, g, request);
  std::vector<int> nodes, numbers;
  for (const auto& page : plan.pages)
    for (const auto& row : page.rows)
      for (const auto& panel : row.panels) {
        nodes.push_back(panel.node);
        numbers.push_back(panel.number);
      }
  EXPECT_EQ(nodes, (std::vector<int>{1, 4, 5}));
  EXPECT_EQ(numbers, (std::vector<int>{2, 5, 6}));
  request.only_panels = {9};
  EXPECT_THROW(plan_pages(tree, g, request), RequestError);
  request = {.mode = PlanRequest::Mode::kFit};
  request.only_panels = {1};
  EXPECT_THROW(check_plan_request(g, request), RequestError);
}

}  // namespace
}  // namespace dyncomic
