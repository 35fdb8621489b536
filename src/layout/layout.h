// Layouts (layouts/*.xml): page geometry, captions, header and footer.
// The format is documented in docs/layout-format.md.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "dyncomic/page/page_geometry.h"

namespace dyncomic {

// Text of a header or footer band, left-, centre- and right-aligned; each may
// hold placeholders ({title}, {page}, {pages}, {file}, {motion}).
struct PageBand {
  std::string left, center, right;

  bool empty() const { return left.empty() && center.empty() && right.empty(); }
};

// Where a page shows its floor map (the body's path on the floor seen from
// above, each panel's stretch numbered), if anywhere.
struct FloorMapPlace {
  enum class Position : std::uint8_t { kNone, kHeader };
  // kHeader: a box at the right end of the header band, which grows to the
  // box's height on pages that show one.
  Position position = Position::kNone;
  double width = 0, height = 0;  // points
};

struct Layout {
  std::string name;  // the <layout name="..."> or the file's stem
  std::string description;
  std::string source;  // the file it was read from, for messages
  // The trim page (what the reader holds), margins, gutters, panel height,
  // caption band, header and footer heights, rows per page: what the page
  // planner (compose/) needs. Points.
  PageGeometry geometry;
  // Printed beyond the trim edge on every side, so backgrounds reach the
  // cut after trimming; the output page is the trim page plus twice this. Points.
  double bleed = 0;
  // Each panel's caption, with placeholders ({frames}, {first}, {last},
  // {time}, {start}, {end}, {duration}, {panel}, {motion}); "\n" breaks lines.
  std::string caption = "{frames}\n{time}";
  PageBand header, footer;
  FloorMapPlace floor_map;  // <floor-map>; none when absent

  // The size of each output page (trim plus bleed), points.
  double media_width() const { return geometry.width + 2 * bleed; }
  double media_height() const { return geometry.height + 2 * bleed; }
};

// Parses a layout. `file_name` is used in messages. Throws InputError
// (file:line:col) for malformed XML, unknown elements or attributes, bad
// values and geometry that leaves no room for one row.
Layout parse_layout(std::string_view text, const std::string& file_name);

// Reads and parses the layout file at `path`.
Layout read_layout_file(const std::string& path);

}  // namespace dyncomic
