#include "dyncomic/render/text_box.h"

#include <algorithm>

#include "dyncomic/render/font_face.h"
#include "dyncomic/render/shaped_text.h"

namespace dyncomic {
namespace {

constexpr double kLineSpacing = 1.15;  // line height / size: tight, as captions are set

TextBox box_for(const Rect& box, const FontStyle& font) {
  TextBox t;
  t.width = box.w;
  t.height = box.h;
  t.max_size = font.size;
  t.min_size = std::min(kMinTextSize, font.size);
  t.line_spacing = kLineSpacing;
  return t;
}

}  // namespace

FittedText fit_text_box(std::string_view text, const Rect& box, const FontStyle& font,
                        const TextOrigin& origin) {
  const FontFace& face = load_font_face(font.file, font.face_index);
  return fit_text(text, box_for(box, font),
                  [&](std::string_view s) { return measure_line(s, face, origin); });
}

FittedText draw_text_box(cairo_t* cr, std::string_view text, const Rect& box, const FontStyle& font,
                         VerticalAlign vertical, const TextOrigin& origin) {
  const FontFace& face = load_font_face(font.file, font.face_index);
  const FittedText fitted = fit_text_box(text, box, font, origin);
  if (fitted.lines.empty()) return fitted;
  const double line_height = fitted.size * kLineSpacing;
  const double block = line_height * static_cast<double>(fitted.lines.size());
  double top = box.y;
  if (vertical == VerticalAlign::kMiddle) top += std::max(0.0, (box.h - block) / 2);
  cairo_save(cr);
  cairo_rectangle(cr, box.x, box.y, box.w, box.h);
  cairo_clip(cr);
  set_text_options(cr);
  for (std::size_t i = 0; i < fitted.lines.size(); ++i) {
    const ShapedLine line = shape_line(fitted.lines[i], face, fitted.size, origin);
    // The line box holds ascent + descent of the primary face, centred in the line height.
    const double em_box = (face.ascender + face.descender) * fitted.size;
    const double baseline = top + line_height * static_cast<double>(i) +
                            (line_height - em_box) / 2 + face.ascender * fitted.size;
    double x = box.x;
    if (font.align == TextAlign::kCenter) x += (box.w - line.width) / 2;
    if (font.align == TextAlign::kRight) x += box.w - line.width;
    draw_line(cr, line, x, baseline, font.color);
  }
  cairo_restore(cr);
  return fitted;
}

}  // namespace dyncomic
