// Page geometry as data: what a layout (layouts/*.xml) says about the page.
#pragma once

#include <string>

namespace dyncomic {

// All lengths in PostScript points (1/72 in).
struct PageGeometry {
  double width = 595.276;  // A4 portrait
  double height = 841.890;
  double margin_top = 36, margin_right = 36, margin_bottom = 36, margin_left = 36;
  double gutter = 8;          // horizontal space between panels in a row
  double row_gutter = 10;     // vertical space between rows (below a row's caption band)
  double panel_height = 110;  // the paper's fixed snapshot height h (§4.3, §6.3)
  // The tallest panels the planner may choose so that a comic fills its
  // pages (compose/page_planner.h); 0 (or panel_height): the height is fixed.
  double panel_height_max = 0;
  double caption_height = 14;  // caption band under each panel
  double header_height = 0;    // bands inside the margins, kept free of rows
  double footer_height = 0;
  int rows_per_page = 0;  // 0 = as many as fit
  // Panels read right to left, top to bottom (manga order): each row starts
  // at the right margin. A time bar's row reads left to right as its axis.
  bool right_to_left = false;

  // Whether the planner chooses the panel height in [panel_height, panel_height_max].
  bool panel_height_varies() const { return panel_height_max > panel_height; }

  double content_width() const { return width - margin_left - margin_right; }
  double content_height() const {
    return height - margin_top - margin_bottom - header_height - footer_height;
  }
};

// What is wrong with `geometry` for planning pages ("" when nothing): lengths
// that are negative or not finite, no room for a panel across or one row
// down, more rows_per_page than fit. Layout files and page planning refuse
// the same geometry with this one message.
std::string page_geometry_problem(const PageGeometry& geometry);

}  // namespace dyncomic
