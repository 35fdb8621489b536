#include "dyncomic/page/page_geometry.h"

#include <cmath>

#include "dyncomic/page/length.h"

namespace dyncomic {

std::string page_geometry_problem(const PageGeometry& g) {
  const struct {
    const char* name;
    double value;
  } lengths[] = {{"page width", g.width},
                 {"page height", g.height},
                 {"top margin", g.margin_top},
                 {"right margin", g.margin_right},
                 {"bottom margin", g.margin_bottom},
                 {"left margin", g.margin_left},
                 {"gutter", g.gutter},
                 {"row gutter", g.row_gutter},
                 {"panel height", g.panel_height},
                 {"caption height", g.caption_height},
                 {"header height", g.header_height},
                 {"footer height", g.footer_height}};
  for (const auto& length : lengths) {
    if (!std::isfinite(length.value) || length.value < 0)
      return std::string("the ") + length.name + " must be a length of 0 or more";
  }
  if (!(g.panel_height > 0)) return "the panel height must be more than 0";
  if (!std::isfinite(g.panel_height_max) || g.panel_height_max < 0 ||
      (g.panel_height_max > 0 && g.panel_height_max < g.panel_height))
    return "the largest panel height (" + points_text(g.panel_height_max) +
           ") must be 0 (fixed) or at least the panel height (" + points_text(g.panel_height) + ")";
  if (!(g.content_width() > 0))
    return "the margins (" + points_text(g.margin_left + g.margin_right) +
           ") leave no room across a page " + points_text(g.width) + " wide";
  const double band = g.panel_height + g.caption_height;
  if (g.content_height() < band)
    return "a page " + points_text(g.height) + " high leaves " + points_text(g.content_height()) +
           " inside its margins, header and footer: less than one row of panel and caption (" +
           points_text(band) + ")";
  if (g.rows_per_page < 0) return "rows per page must be 0 (as many as fit) or more";
  if (g.rows_per_page > 0) {
    const double needed = g.rows_per_page * band + (g.rows_per_page - 1) * g.row_gutter;
    if (needed > g.content_height())
      return std::to_string(g.rows_per_page) + " rows per page need " + points_text(needed) +
             " but the page has " + points_text(g.content_height()) + " inside its margins";
  }
  return "";
}

}  // namespace dyncomic
