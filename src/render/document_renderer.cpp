#include "dyncomic/render/document_renderer.h"

#include <algorithm>
#include <memory>

#include "dyncomic/common/str_cat.h"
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
// Space between a panel and its caption's first line, points.
constexpr double kCaptionGap = 1.5;

std::string replace_all(std::string text, std::string_view key, std::string_view value) {
  for (std::size_t at = text.find(key); at != std::string::npos;
       at = text.find(key, at + value.size()))
    text.replace(at, key.size(), value);
  return text;
}

struct PageText {
  std::string title, motion, file;
  int page = 0, pages = 0;  // 1-based page number, count
};

std::string expand_band(const std::string& text, const PageText& values) {
  std::string result = replace_all(text, "{title}", values.title);
  result = replace_all(result, "{motion}", values.motion);
  result = replace_all(result, "{file}", values.file);
  result = replace_all(result, "{page}", std::to_string(values.page));
  return replace_all(result, "{pages}", std::to_string(values.pages));
}

// A header or footer: left, centre and right parts on one line. The centre
// part is centred on the page when it fits between the others; otherwise
// the three share the width in proportion to their natural widths.
void paint_band(cairo_t* cr, const PageBand& band, const Rect& area, const FontStyle& font,
                const PageText& values, const ComicDocument& document, const Layout& layout) {
  if (band.empty() || area.h <= 0 || area.w <= 0) return;
  const std::string parts[3] = {expand_band(band.left, values), expand_band(band.center, values),
                                expand_band(band.right, values)};
  const std::string* sources[3] = {&band.left, &band.center, &band.right};
  std::string origins[3];
  double widths[3] = {0, 0, 0};
  const FontFace& face = load_font_face(font.file, font.face_index);
  for (int k = 0; k < 3; ++k) {
    origins[k] = sources[k]->find("{title}") != std::string::npos ? document.title_origin
                 : sources[k]->find("{motion}") != std::string::npos ||
                         sources[k]->find("{file}") != std::string::npos
                     ? document.text_origin
                     : layout.source;
    if (!parts[k].empty()) widths[k] = shape_line(parts[k], face, font.size, origins[k]).width;
  }
  Rect boxes[3];
  const double side = std::max(widths[0], widths[2]);
  if (widths[1] + 2 * (side + kBandGap) <= area.w) {
    boxes[0] = {area.x, area.y, side + 0.5, area.h};
    boxes[2] = {area.x + area.w - side - 0.5, area.y, side + 0.5, area.h};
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
    if (parts[k].empty()) continue;
    FontStyle part = font;
    part.align = kAligns[k];
    draw_text_box(cr, parts[k], boxes[k], part, VerticalAlign::kMiddle, origins[k]);
  }
}

void paint_page(cairo_t* cr, const ComicDocument& document, int index, const Layout& layout,
                const ComicTemplate& look, const BackgroundPainter* background) {
  const DocumentPage& page = document.pages[static_cast<std::size_t>(index)];
  const PageGeometry& g = layout.geometry;
  cairo_set_source_rgba(cr, look.page_color.r, look.page_color.g, look.page_color.b,
                        look.page_color.a);
  cairo_paint(cr);
  if (background != nullptr) background->paint(cr, layout.media_width(), layout.media_height());
  // Everything else is placed on the trim page.
  cairo_translate(cr, layout.bleed, layout.bleed);
  const PageText values{document.title, page.motion, page.file, index + 1,
                        static_cast<int>(document.pages.size())};
  paint_band(cr, layout.header, {g.margin_left, g.margin_top, g.content_width(), g.header_height},
             look.header_font, values, document, layout);
  paint_band(cr, layout.footer,
             {g.margin_left, g.height - g.margin_bottom - g.footer_height, g.content_width(),
              g.footer_height},
             look.footer_font, values, document, layout);
  for (const PanelContent& panel : page.panels) {
    paint_panel(cr, panel.scene, panel.panel, look);
    const Rect caption{panel.caption.x, panel.caption.y + kCaptionGap, panel.caption.w,
                       panel.caption.h - kCaptionGap};
    if (!panel.caption_text.empty() && caption.h > 0) {
      draw_text_box(cr, panel.caption_text, caption, look.caption_font, VerticalAlign::kTop,
                    document.text_origin);
    }
  }
}

}  // namespace

std::string render_document(const ComicDocument& document, const Layout& layout,
                            const ComicTemplate& look, const RenderOptions& options) {
  std::unique_ptr<BackgroundPainter> background;
  if (look.background) background = std::make_unique<BackgroundPainter>(*look.background);
  SurfaceRequest request;
  request.page_width = layout.media_width();
  request.page_height = layout.media_height();
  request.pages = std::max<int>(1, static_cast<int>(document.pages.size()));
  request.title = document.title;
  request.subject = "Dynamic comic (Choi et al. 2013)";
  request.outline = document.outline;
  return render_pages(request, options, [&](cairo_t* cr, int page) {
    if (document.pages.empty()) {
      cairo_set_source_rgba(cr, look.page_color.r, look.page_color.g, look.page_color.b,
                            look.page_color.a);
      cairo_paint(cr);
      return;
    }
    paint_page(cr, document, page, layout, look, background.get());
  });
}

}  // namespace dyncomic
