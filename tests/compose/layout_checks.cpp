#include "layout_checks.h"

#include <string>

#include <gtest/gtest.h>

namespace dyncomic::testing {
namespace {

// Rounding of sums of a few hundred widths stays far below this (points).
constexpr double kTolerance = 1e-6;

std::string describe(const Rect& r) {
  return "(" + std::to_string(r.x) + ", " + std::to_string(r.y) + ", " + std::to_string(r.w) +
         " × " + std::to_string(r.h) + ")";
}

bool overlap(const Rect& a, const Rect& b) {
  return a.x + kTolerance < b.x + b.w && b.x + kTolerance < a.x + a.w &&
         a.y + kTolerance < b.y + b.h && b.y + kTolerance < a.y + a.h;
}

}  // namespace

std::vector<PanelPlacement> panels_in_order(const PageLayout& layout) {
  std::vector<PanelPlacement> panels;
  for (const PageLayoutPage& page : layout.pages)
    for (const RowLayout& row : page.rows)
      for (const PanelPlacement& panel : row.panels) panels.push_back(panel);
  return panels;
}

void expect_valid_layout(const SnapshotTree& tree, const PageLayout& layout) {
  const PageGeometry& g = layout.geometry;
  const double left = g.margin_left, right = g.width - g.margin_right;
  const double top = g.margin_top + g.header_height;
  const double bottom = g.height - g.margin_bottom - g.footer_height;
  ASSERT_FALSE(layout.pages.empty());
  int next_frame = 0;
  for (std::size_t p = 0; p < layout.pages.size(); ++p) {
    SCOPED_TRACE("page " + std::to_string(p + 1));
    const PageLayoutPage& page = layout.pages[p];
    EXPECT_FALSE(page.rows.empty());
    std::vector<Rect> rects;
    for (std::size_t r = 0; r < page.rows.size(); ++r) {
      SCOPED_TRACE("row " + std::to_string(r + 1));
      const RowLayout& row = page.rows[r];
      EXPECT_FALSE(row.panels.empty());
      EXPECT_LE(row.width, g.content_width() + kTolerance);
      EXPECT_DOUBLE_EQ(row.height, g.panel_height);
      for (const PanelPlacement& panel : row.panels) {
        SCOPED_TRACE("node " + std::to_string(panel.node));
        ASSERT_GE(panel.node, 0);
        ASSERT_LT(panel.node, static_cast<int>(tree.nodes.size()));
        EXPECT_EQ(panel.frames, tree.nodes[panel.node].snapshot.range);
        EXPECT_EQ(panel.frames.first, next_frame) << "panels do not tile the frames in order";
        next_frame = panel.frames.last + 1;
        EXPECT_DOUBLE_EQ(panel.panel.y, row.y);
        EXPECT_DOUBLE_EQ(panel.panel.h, row.height);
        EXPECT_GT(panel.panel.w, 0);
        EXPECT_GT(panel.natural_width, 0);
        EXPECT_GE(panel.panel.x, left - kTolerance);
        EXPECT_LE(panel.panel.x + panel.panel.w, left + row.width + kTolerance);
        EXPECT_DOUBLE_EQ(panel.caption.x, panel.panel.x);
        EXPECT_DOUBLE_EQ(panel.caption.w, panel.panel.w);
        EXPECT_DOUBLE_EQ(panel.caption.y, panel.panel.y + panel.panel.h);
        EXPECT_DOUBLE_EQ(panel.caption.h, g.caption_height);
        for (const Rect& rect : {panel.panel, panel.caption}) {
          EXPECT_GE(rect.x, left - kTolerance) << describe(rect);
          EXPECT_LE(rect.x + rect.w, right + kTolerance) << describe(rect);
          EXPECT_GE(rect.y, top - kTolerance) << describe(rect);
          EXPECT_LE(rect.y + rect.h, bottom + kTolerance) << describe(rect);
          for (const Rect& other : rects)
            EXPECT_FALSE(overlap(rect, other)) << describe(rect) << " overlaps " << describe(other);
          rects.push_back(rect);
        }
      }
    }
  }
  EXPECT_EQ(next_frame, tree.frame_count) << "panels end before the last frame";
}

}  // namespace dyncomic::testing
