// A rectangle on a page.
#pragma once

namespace dyncomic {

// An axis-aligned rectangle in points, y growing downwards from the page's top-left.
struct Rect {
  double x = 0, y = 0, w = 0, h = 0;
};

}  // namespace dyncomic
