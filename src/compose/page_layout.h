// A laid-out comic: pages → rows → panel rectangles, in points.
#pragma once

#include <string>
#include <vector>

#include "dyncomic/compose/page_geometry.h"
#include "dyncomic/common/frame_range.h"

namespace dyncomic {

// An axis-aligned rectangle in points, y growing downwards from the page's top-left.
struct Rect {
  double x = 0, y = 0, w = 0, h = 0;
};

struct PanelPlacement {
  int node = 0;  // index into SnapshotTree::nodes
  FrameRange frames;
  Rect panel;                // where the picture goes
  Rect caption;              // the caption box under it
  double natural_width = 0;  // panel width at the panel height before justification
};

struct RowLayout {
  double y = 0;       // top of the row's panels
  double height = 0;  // panel height (captions below it)
  double width = 0;   // the row's available width
  std::vector<PanelPlacement> panels;
};

struct PageLayoutPage {
  std::vector<RowLayout> rows;
};

struct PageLayout {
  PageGeometry geometry;
  std::string mode;  // "panels", "threshold", "fit", "timebar", "default"
  std::vector<PageLayoutPage> pages;
  double row_cost = 0;  // Σ (row width − natural row length)², pt², for "fit"
};

}  // namespace dyncomic
