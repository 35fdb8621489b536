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

// Crop marks (the print shop's cut lines): each starts kCropMarkOffset
// beyond the bleed, so none prints on the page, and is kCropMarkLength long;
// the media box grows by kCropMarkSpace on every side to hold them. Points:
// 3 pt and 1/4 in are the marks of common imposition tools.
inline constexpr double kCropMarkOffset = 3;
inline constexpr double kCropMarkLength = 18;
inline constexpr double kCropMarkSpace = kCropMarkOffset + kCropMarkLength + 3;

struct Layout {
  std::string name;  // the <layout name="..."> or the file's stem
  std::string description;
  std::string source;  // the file it was read from, for messages
  // The trim page (what the reader holds), margins, gutters, panel height,
  // caption band, header and footer heights, rows per page: what the page
  // planner (compose/) needs; <page reading="rtl"> sets its right_to_left. Points.
  PageGeometry geometry;
  // Printed beyond the trim edge on every side, so backgrounds reach the
  // cut after trimming; the output page is the trim page plus twice this. Points.
  double bleed = 0;
  // <page crop-marks="true">: crop marks at the trim lines, drawn outside
  // the bleed on a media box kCropMarkSpace larger on every side.
  bool crop_marks = false;
  // Each panel's caption, with placeholders ({frames}, {first}, {last},
  // {time}, {start}, {end}, {duration}, {panel}, {motion}); "\n" breaks lines.
  std::string caption = "{frames}\n{time}";
  PageBand header, footer;
  FloorMapPlace floor_map;  // <floor-map>; none when absent

  // Room beyond the bleed on every side for crop marks; 0 without them. Points.
  double mark_space() const;
  // The size of each output page (trim plus bleed, plus the crop marks'
  // room), points.
  double media_width() const { return geometry.width + 2 * (bleed + mark_space()); }
  double media_height() const { return geometry.height + 2 * (bleed + mark_space()); }
};

// Parses a layout. `file_name` is used in messages. Throws InputError
// (file:line:col) for malformed XML, unknown elements or attributes, bad
// values and geometry that leaves no room for one row.
Layout parse_layout(std::string_view text, const std::string& file_name);

// Reads and parses the layout file at `path`.
Layout read_layout_file(const std::string& path);

}  // namespace dyncomic
