#include "dyncomic/render/document_renderer.h"

#include <algorithm>
#include <memory>

#include "dyncomic/document/timebar_document.h"
#include "dyncomic/render/background_sheet.h"
#include "dyncomic/render/font_face.h"
#include "dyncomic/render/panel_painter.h"
#include "dyncomic/render/render_surface.h"
#include "dyncomic/render/shaped_text.h"
#include "dyncomic/render/text_box.h"

namespace dyncomic {
namespace {

// Space kept between the parts of a header or footer, points.
constexpr double kBandGap = 8;
// Each side part of a band gets this much more than its measured width, so
// rounding never clips its last glyph, points.
constexpr double kBandSlack = 0.5;
// Time axis: panel boundaries stand this far above the axis, points; the
// boundary ticks are this fraction of the axis' width, never thinner than
// kMinTickWidth; links are outlined this thick and filled with the
// template's link colour at kLinkOpacity.
constexpr double kBoundaryTick = 4;
constexpr double kBoundaryTickWidthFraction = 0.75;
constexpr double kMinTickWidth = 0.4;
constexpr double kLinkOutlineWidth = 0.5;
constexpr double kLinkOpacity = 0.28;

void set_color(cairo_t* cr, const Color& c, double alpha = 1) {
  cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a * alpha);
}

const FontStyle& font_of(const ComicTemplate& look, FontRole role) {
  switch (role) {
    case FontRole::kHeader:
      return look.header_font;
    case FontRole::kFooter:
      return look.footer_font;
    case FontRole::kCaption:
      break;
  }
  return look.caption_font;
}

void draw_placed(cairo_t* cr, const PlacedText& text, const ComicTemplate& look) {
  FontStyle font = font_of(look, text.font);
  if (text.align) font.align = *text.align;
  draw_text_box(cr, text.text, text.box, font, text.vertical, text.origin);
}

// A header or footer: left, centre and right parts on one line. The centre
// part is centred on the page when it fits between the others; otherwise
// the three share the width in proportion to their natural widths.
void paint_band(cairo_t* cr, const DocumentBand& band, const ComicTemplate& look) {
  const Rect& area = band.area;
  if (band.empty() || area.h <= 0 || area.w <= 0) return;
  const FontStyle& font = font_of(look, band.font);
  double widths[3] = {0, 0, 0};
  const FontFace& face = load_font_face(font.file, font.face_index);
  for (int k = 0; k < 3; ++k) {
    if (!band.parts[k].empty())
      widths[k] = shape_line(band.parts[k], face, font.size, band.origins[k]).width;
  }
  Rect boxes[3];
  const double side = std::max(widths[0], widths[2]);
  if (widths[1] + 2 * (side + kBandGap) <= area.w) {
    boxes[0] = {area.x, area.y, side + kBandSlack, area.h};
    boxes[2] = {area.x + area.w - side - kBandSlack, area.y, side + kBandSlack, area.h};
    boxes[1] = {area.x + side + kBandGap, area.y, area.w - 2 * (side + kBandGap), area.h};
  } else {
    const int present = (widths[0] > 0) + (widths[1] > 0) + (widths[2] > 0);
    const double room = area.w - kBandGap * std::max(0, present - 1);
    const double total = widths[0] + widths[1] + widths[2];
    double x = area.x;
    for (int k = 0; k < 3; ++k) {
      const double share = total > 0 ? room * widths[k] / total : 0;
      boxes[k] = {x, area.y, share, area.h};
      if (widths[k] > 0) x += share + kBandGap;
    }
  }
  static constexpr TextAlign kAligns[3] = {TextAlign::kLeft, TextAlign::kCenter, TextAlign::kRight};
  for (int k = 0; k < 3; ++k) {
    if (band.parts[k].empty()) continue;
    FontStyle part = font;
    part.align = kAligns[k];
    draw_text_box(cr, band.parts[k], boxes[k], part, VerticalAlign::kMiddle, band.origins[k]);
  }
}

// Each panel's link to its stretch of the axis, under the panels.
void paint_links(cairo_t* cr, const TimeAxis& axis, const ComicTemplate& look) {
  for (const TimeAxis::Link& link : axis.links) {
    cairo_move_to(cr, link.left, link.top);
    cairo_line_to(cr, link.right, link.top);
    cairo_line_to(cr, link.last, axis.y);
    cairo_line_to(cr, link.first, axis.y);
    cairo_close_path(cr);
    set_color(cr, look.timebar.link, kLinkOpacity);
    cairo_fill_preserve(cr);
    set_color(cr, look.timebar.link);
    cairo_set_line_width(cr, kLinkOutlineWidth);
    cairo_stroke(cr);
  }
}

// The axis, panel boundaries above it, time ticks and their labels below.
void paint_axis(cairo_t* cr, const TimeAxis& axis, const ComicTemplate& look) {
  set_color(cr, look.timebar.axis);
  cairo_set_line_width(cr, look.timebar.axis_width);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_SQUARE);
  cairo_move_to(cr, axis.x, axis.y);
  cairo_line_to(cr, axis.x + axis.width, axis.y);
  cairo_stroke(cr);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
  cairo_set_line_width(
      cr, std::max(kMinTickWidth, look.timebar.axis_width * kBoundaryTickWidthFraction));
  for (const double x : axis.boundaries) {
    cairo_move_to(cr, x, axis.y - kBoundaryTick);
    cairo_line_to(cr, x, axis.y);
  }
  cairo_stroke(cr);
  for (const TimeAxis::Tick& tick : axis.ticks) {
    set_color(cr, look.timebar.axis);
    cairo_move_to(cr, tick.x, axis.y);
    cairo_line_to(cr, tick.x, axis.y + kTimebarTimeTick);
    cairo_stroke(cr);
    draw_placed(cr, tick.label, look);
  }
}

void paint_page(cairo_t* cr, const ComicDocument& document, const DocumentPage& page,
                const ComicTemplate& look, const BackgroundPainter* background) {
  set_color(cr, look.page_color);
  cairo_paint(cr);
  if (background != nullptr) background->paint(cr, document.width, document.height);
  // Everything else is placed on the trim page.
  cairo_translate(cr, document.bleed, document.bleed);
  paint_band(cr, page.header, look);
  paint_band(cr, page.footer, look);
  if (page.title) draw_placed(cr, *page.title, look);
  if (page.axis) paint_links(cr, *page.axis, look);
  for (const PanelContent& panel : page.panels) {
    paint_panel(cr, panel.scene, panel.panel, look);
    if (panel.caption) draw_placed(cr, *panel.caption, look);
  }
  if (page.axis) paint_axis(cr, *page.axis, look);
}

}  // namespace

std::string render_document(const ComicDocument& document, const ComicTemplate& look,
                            const RenderOptions& options) {
  std::unique_ptr<BackgroundPainter> background;
  if (look.background) background = std::make_unique<BackgroundPainter>(*look.background);
  SurfaceRequest request;
  request.page_width = document.width;
  request.page_height = document.height;
  request.pages = std::max<int>(1, static_cast<int>(document.pages.size()));
  request.title = document.title;
  request.subject = document.subject;
  request.outline = document.outline;
  request.source = look.source;
  return render_pages(request, options, [&](cairo_t* cr, int page) {
    if (document.pages.empty()) {
      set_color(cr, look.page_color);
      cairo_paint(cr);
      return;
    }
    paint_page(cr, document, document.pages[static_cast<std::size_t>(page)], look,
               background.get());
  });
}

}  // namespace dyncomic
