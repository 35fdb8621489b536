// A finished document: everything the renderer draws, placed on its pages.
//
// The document stage makes one from a motion's tree, a page plan and a
// layout (comic pages, the time-bar figure); the render stage only draws it,
// in the look of a template, as PDF, SVG or PNG. Positions are in points,
// y down from the top-left corner of the trim page.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "dyncomic/common/error.h"
#include "dyncomic/layout/comic_template.h"
#include "dyncomic/page/rect.h"
#include "dyncomic/snapshot/scene2d.h"

namespace dyncomic {

// Which of the template's fonts a text is set in.
// kHeading: a heading inside the page (a catalog's section and motion
// headings, its index lines' section names).
enum class FontRole : std::uint8_t { kCaption, kHeader, kFooter, kHeading };

enum class VerticalAlign : std::uint8_t { kTop, kMiddle };

// A text in a box: fitted (shrunk, wrapped) and clipped to it when drawn.
struct PlacedText {
  std::string text;  // "\n" breaks lines
  Rect box;
  FontRole font = FontRole::kCaption;
  std::optional<TextAlign> align;  // across the box; nullopt: the template's for that font
  VerticalAlign vertical = VerticalAlign::kTop;
  TextOrigin origin;  // named by errors about the text
  // Where the box shortens it (an ellipsis), a PDF keeps the whole text in
  // a text annotation at the box (a panel's notes).
  bool keep_whole = false;
};

// One panel: the snapshot picture of a duration (§4) and its caption.
struct PanelContent {
  Rect panel;
  Scene2D scene;
  std::optional<PlacedText> caption;
};

// A header or footer: three parts on one line, left-, centre- and
// right-aligned in `area`; the renderer shares the width between them by
// their measured widths. Placeholders are already replaced.
struct DocumentBand {
  Rect area;
  FontRole font = FontRole::kHeader;
  std::array<std::string, 3> parts;  // left, centre, right
  std::array<TextOrigin, 3> origins;

  bool empty() const { return parts[0].empty() && parts[1].empty() && parts[2].empty(); }
};

// The time axis of a comic-guided time bar (§6.2, Fig. 4 of the paper): a
// line standing for all frames under the panels, each panel joined to the
// stretch of it that its frames cover.
struct TimeAxis {
  double x = 0, width = 0, y = 0;  // the line from (x, y) to (x + width, y)
  // A panel's link: from its bottom edge [left, right] at height `top` down
  // to [first, last] on the axis.
  struct Link {
    double left = 0, right = 0, top = 0, first = 0, last = 0;
  };
  std::vector<Link> links;         // one per panel, in panel order
  std::vector<double> boundaries;  // x of the panel boundaries: ticks above the axis
  // Round times of the file's clock: a tick below the axis and its label.
  struct Tick {
    double x = 0;
    PlacedText label;
  };
  std::vector<Tick> ticks;
};

// A floor map: the bodies' paths on the floor seen from above (the whole
// motion's, faint, one per subject), the stretches of this page's panels
// over them, numbered as the panels. Page points.
struct FloorMap {
  Rect box;
  std::vector<std::vector<Eigen::Vector2d>> paths;
  struct Stretch {
    int path = 0;  // the subject's path (index into paths) it lies on
    std::vector<Eigen::Vector2d> points;
    std::optional<PlacedText> label;  // the panel's number; none where it would cover another
  };
  std::vector<Stretch> stretches;  // in panel order, subject after subject
};

// A drawing made beforehand, as the bytes of a one-page PDF, and where it goes.
struct PlacedDrawing {
  Rect box;
  std::string pdf;
};

struct DocumentPage {
  DocumentBand header, footer;
  std::optional<FloorMap> floor_map;
  std::optional<PlacedText> title;  // a figure's own title line (the time-bar figure)
  std::vector<PanelContent> panels;
  std::optional<TimeAxis> axis;  // drawn with its links under the panels
  // Further texts on the page, drawn after the panels: a catalog's
  // headings, description bands, index and "not included" lines.
  std::vector<PlacedText> texts;
  // Panels drawn beforehand (render_panels_pdf: a catalog's rows, drawn on
  // its workers or kept in its cache), each a one-page PDF exactly `box`
  // in size, placed there after everything else on the page. PDF output
  // only.
  std::vector<PlacedDrawing> drawings;
};

// An entry of the PDF outline (bookmarks).
struct OutlineEntry {
  std::string label;
  int page = 0;     // 0-based page it leads to
  int parent = -1;  // index of the parent entry; -1 at the top level
};

struct ComicDocument {
  std::string title;    // PDF title, SVG <title>
  std::string subject;  // PDF subject
  // Each output page (the PDF's MediaBox): the trim page plus the bleed on
  // every side, plus, with crop marks, the marks' room beyond it. Points.
  double width = 0, height = 0;
  double bleed = 0;       // printed beyond the trim edge on every side
  double mark_space = 0;  // beyond the bleed on every side: where crop marks go
  // The crop marks, from point (x0, y0) to (x1, y1) on the output page, all
  // outside the bleed box; none when the layout asks for none.
  struct Line {
    double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  };
  std::vector<Line> crop_marks{};

  // Where the trim page starts on the output page, both ways.
  double trim_offset() const { return bleed + mark_space; }
  // The page as cut (PDF TrimBox) and as printed (BleedBox), on the output page.
  Rect trim_box() const {
    return {trim_offset(), trim_offset(), width - 2 * trim_offset(), height - 2 * trim_offset()};
  }
  Rect bleed_box() const {
    return {mark_space, mark_space, width - 2 * mark_space, height - 2 * mark_space};
  }
  std::vector<DocumentPage> pages;
  std::vector<OutlineEntry> outline;  // parents before children
};

}  // namespace dyncomic
