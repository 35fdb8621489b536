// A laid-out comic: pages → rows → panel rectangles, in points.
#pragma once

#include <string>
#include <vector>

#include "dyncomic/common/frame_range.h"
#include "dyncomic/page/page_geometry.h"
#include "dyncomic/page/rect.h"

namespace dyncomic {

struct PanelPlacement {
  int node = 0;    // index into SnapshotTree::nodes
  int number = 0;  // the panel's 1-based number in the comic ({panel})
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
