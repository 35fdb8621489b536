#include "dyncomic/render/document_renderer.h"

#include <algorithm>
#include <memory>
#include <numbers>

#include "dyncomic/document/timebar_document.h"
#include "dyncomic/render/background_sheet.h"
#include "dyncomic/render/font_face.h"
#include "dyncomic/render/panel_painter.h"
#include "dyncomic/render/pdf_boxes.h"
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
// Floor map: its frame, the whole path and this page's stretches, points;
// every other stretch this much lighter; the arrowhead's length, points.
constexpr double kFloorMapFrameWidth = 0.6;
constexpr double kFloorMapPathWidth = 0.8;
constexpr double kFloorMapStretchWidth = 1.4;
constexpr double kFloorMapLightTone = 0.4;
// The whole path (other pages' stretches) is the ground colour this much
// towards the fill, so this page's lighter stretches still stand out.
constexpr double kFloorMapPathFade = 0.45;
constexpr double kFloorMapArrow = 4.5;
// The start dot's radius in stretch widths, the arrowhead's half width in
// its lengths (as the panels' trajectories draw them).
constexpr double kFloorMapStartDot = 1.4;
constexpr double kFloorMapArrowHalfWidth = 0.45;
// Crop marks: 0.25 pt, the hairline print shops expect.
constexpr double kCropMarkWidth = 0.25;

void set_color(cairo_t* cr, const Color& c, double alpha = 1) {
  cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a * alpha);
}

const FontStyle& font_of(const ComicTemplate& look, FontRole role) {
  switch (role) {
    case FontRole::kHeader:
      return look.header_font;
    case FontRole::kFooter:
      return look.footer_font;
    case FontRole::kHeading:
      return look.heading_font;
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

// The floor map: its box as a panel, the whole path faint, this page's
// stretches over it in the figure's colour (every other one lighter, so
// their ends show), a dot where the page's first starts, an arrowhead where
// its last ends, and the panels' numbers.
void paint_floor_map(cairo_t* cr, const FloorMap& map, const ComicTemplate& look) {
  cairo_save(cr);
  panel_path(cr, map.box, look);
  set_color(cr, look.panel.fill);
  cairo_fill_preserve(cr);
  set_color(cr, look.panel.frame_color);
  cairo_set_line_width(cr, kFloorMapFrameWidth);
  cairo_stroke_preserve(cr);
  cairo_clip(cr);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  const auto stroke = [&](const std::vector<Eigen::Vector2d>& line) {
    if (line.size() < 2) return;
    cairo_move_to(cr, line[0].x(), line[0].y());
    for (std::size_t i = 1; i < line.size(); ++i) cairo_line_to(cr, line[i].x(), line[i].y());
    cairo_stroke(cr);
  };
  set_color(cr, mix(look.ground.color, look.panel.fill, kFloorMapPathFade));
  cairo_set_line_width(cr, kFloorMapPathWidth);
  for (const auto& path : map.paths) stroke(path);
  const Color light = mix(look.figure.color, look.panel.fill, kFloorMapLightTone);
  cairo_set_line_width(cr, kFloorMapStretchWidth);
  for (std::size_t k = 0; k < map.stretches.size(); ++k) {
    set_color(cr, k % 2 == 0 ? look.figure.color : light);
    stroke(map.stretches[k].points);
  }
  // Per subject's path: a dot where its first stretch starts, an arrowhead
  // where its last ends.
  set_color(cr, look.figure.color);
  for (int path = 0; path < static_cast<int>(map.paths.size()); ++path) {
    const FloorMap::Stretch* first = nullptr;
    const FloorMap::Stretch* last = nullptr;
    for (const FloorMap::Stretch& stretch : map.stretches) {
      if (stretch.path != path || stretch.points.empty()) continue;
      if (!first) first = &stretch;
      last = &stretch;
    }
    if (!first) continue;
    const Eigen::Vector2d start = first->points.front();
    cairo_arc(cr, start.x(), start.y(), kFloorMapStretchWidth * kFloorMapStartDot, 0,
              2 * std::numbers::pi);
    cairo_fill(cr);
    const auto& line = last->points;
    const Eigen::Vector2d tip = line.back();
    Eigen::Vector2d back = line.front();
    for (std::size_t i = line.size() - 1; i-- > 0;) {
      back = line[i];
      if ((tip - line[i]).norm() >= kFloorMapArrow) break;
    }
    if ((tip - back).norm() < kFloorMapArrow / 2) continue;  // it stays: the dot says so
    const Eigen::Vector2d along = (tip - back).normalized(), across(-along.y(), along.x());
    const Eigen::Vector2d base = tip - along * kFloorMapArrow;
    cairo_move_to(cr, tip.x(), tip.y());
    cairo_line_to(cr, base.x() + across.x() * kFloorMapArrow * kFloorMapArrowHalfWidth,
                  base.y() + across.y() * kFloorMapArrow * kFloorMapArrowHalfWidth);
    cairo_line_to(cr, base.x() - across.x() * kFloorMapArrow * kFloorMapArrowHalfWidth,
                  base.y() - across.y() * kFloorMapArrow * kFloorMapArrowHalfWidth);
    cairo_close_path(cr);
    cairo_fill(cr);
  }
  for (const FloorMap::Stretch& stretch : map.stretches)
    if (stretch.label) draw_placed(cr, *stretch.label, look);
  cairo_restore(cr);
}

// Crop marks in registration black (every ink at full, so they print on
// every plate), hairline thin.
void paint_crop_marks(cairo_t* cr, const std::vector<ComicDocument::Line>& marks) {
  if (marks.empty()) return;
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, kCropMarkWidth);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
  for (const ComicDocument::Line& mark : marks) {
    cairo_move_to(cr, mark.x0, mark.y0);
    cairo_line_to(cr, mark.x1, mark.y1);
  }
  cairo_stroke(cr);
}

void paint_page(cairo_t* cr, const ComicDocument& document, const DocumentPage& page,
                const ComicTemplate& look, const BackgroundPainter* background) {
  // The page colour and background sheet reach the bleed box's edges; the
  // crop marks' room beyond stays blank paper.
  const Rect bleed = document.bleed_box();
  cairo_save(cr);
  if (document.mark_space > 0) {
    cairo_translate(cr, bleed.x, bleed.y);
    cairo_rectangle(cr, 0, 0, bleed.w, bleed.h);
    cairo_clip(cr);
  }
  set_color(cr, look.page_color);
  cairo_paint(cr);
  if (background != nullptr) background->paint(cr, bleed.w, bleed.h);
  cairo_restore(cr);
  paint_crop_marks(cr, document.crop_marks);
  // Everything else is placed on the trim page.
  cairo_translate(cr, document.trim_offset(), document.trim_offset());
  paint_band(cr, page.header, look);
  paint_band(cr, page.footer, look);
  if (page.floor_map) paint_floor_map(cr, *page.floor_map, look);
  if (page.title) draw_placed(cr, *page.title, look);
  if (page.axis) paint_links(cr, *page.axis, look);
  for (const PanelContent& panel : page.panels) {
    paint_panel(cr, panel.scene, panel.panel, look);
    if (panel.caption) draw_placed(cr, *panel.caption, look);
  }
  if (page.axis) paint_axis(cr, *page.axis, look);
  for (const PlacedText& text : page.texts) draw_placed(cr, text, look);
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
  // A print shop's boxes where the page has a bleed or crop marks; without
  // them every box is the media box, as PDF's defaults make it.
  if (document.bleed > 0 || document.mark_space > 0)
    request.boxes = PageBoxes{document.trim_box(), document.bleed_box()};
  // Notes the caption band shortens keep their whole text in the PDF.
  if (options.format == OutputFormat::kPdf) {
    for (std::size_t p = 0; p < document.pages.size(); ++p) {
      for (const PanelContent& panel : document.pages[p].panels) {
        if (!panel.caption || !panel.caption->keep_whole) continue;
        const PlacedText& caption = *panel.caption;
        FontStyle font = font_of(look, caption.font);
        if (caption.align) font.align = *caption.align;
        if (!fit_text_box(caption.text, caption.box, font, caption.origin).truncated) continue;
        Rect box = caption.box;
        box.x += document.trim_offset();
        box.y += document.trim_offset();
        request.notes.push_back({static_cast<int>(p), box, caption.text});
      }
    }
  }
  for (std::size_t p = 0; p < document.pages.size(); ++p)
    for (const PlacedDrawing& drawing : document.pages[p].drawings) {
      Rect box = drawing.box;
      box.x += document.trim_offset();
      box.y += document.trim_offset();
      request.drawings.push_back({static_cast<int>(p), box, drawing.pdf});
    }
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

std::string render_panels_pdf(std::span<const PanelContent> panels, const Rect& box,
                              const ComicTemplate& look, const std::string& subject) {
  SurfaceRequest request;
  request.page_width = box.w;
  request.page_height = box.h;
  request.subject = subject;
  request.source = look.source;
  return render_pages(request, RenderOptions{}, [&](cairo_t* cr, int) {
    cairo_translate(cr, -box.x, -box.y);
    for (const PanelContent& panel : panels) paint_panel(cr, panel.scene, panel.panel, look);
  });
}

bool is_panels_pdf(std::string_view pdf, const Rect& box, const std::string& subject) {
  return is_pdf_drawing(pdf, box.w, box.h, subject);
}

}  // namespace dyncomic
