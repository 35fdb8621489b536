// One line of text shaped by HarfBuzz, ready for Cairo to draw.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <cairo.h>

#include "dyncomic/common/error.h"
#include "dyncomic/layout/color.h"
#include "dyncomic/render/font_face.h"

namespace dyncomic {

// A stretch of a line drawn with one face.
struct GlyphRun {
  const FontFace* face = nullptr;
  std::string utf8;                            // the run's text (for the PDF's text layer)
  std::vector<cairo_glyph_t> glyphs;           // x, y in points from the line's origin (baseline)
  std::vector<cairo_text_cluster_t> clusters;  // glyphs ↔ bytes of utf8
  bool backward = false;                       // right-to-left run
};

struct ShapedLine {
  std::vector<GlyphRun> runs;
  double size = 0;     // points
  double width = 0;    // advance width, points
  double ascent = 0;   // above the baseline, points (largest of the faces used)
  double descent = 0;  // below the baseline, points
};

// Shapes `utf8` at `size` points with `primary`, taking characters it lacks
// from system fonts (fontconfig). Throws the error of `origin` (the file or
// request field the text came from: InputError or RequestError) naming the
// first character no installed font has: never boxes of missing glyphs.
// Invalid UTF-8 shows as U+FFFD.
ShapedLine shape_line(std::string_view utf8, const FontFace& primary, double size,
                      const TextOrigin& origin);

// Advance width of `utf8` at 1 pt, shaped as shape_line() does; widths scale
// linearly with size because nothing is hinted.
double measure_line(std::string_view utf8, const FontFace& primary, const TextOrigin& origin);

// Draws the line with its baseline origin at (x, baseline), in `color`.
void draw_line(cairo_t* cr, const ShapedLine& line, double x, double baseline, const Color& color);

// Sets Cairo's font options for text that looks the same in PDF, SVG and PNG
// (no hinting of outlines or metrics).
void set_text_options(cairo_t* cr);

}  // namespace dyncomic
