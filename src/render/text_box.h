// Text in a box: shaped (HarfBuzz), fitted (shrink, wrap), drawn (Cairo).
#pragma once

#include <string_view>

#include <cairo.h>

#include "dyncomic/common/error.h"
#include "dyncomic/document/comic_document.h"
#include "dyncomic/layout/comic_template.h"
#include "dyncomic/page/rect.h"
#include "dyncomic/render/text_fitting.h"

namespace dyncomic {

// The smallest caption size, points: 4.5 pt is about the least that stays
// legible in print (the footnote sizes of dense technical figures).
inline constexpr double kMinTextSize = 4.5;

// Fits `text` into `box` with `font` (shrinking no lower than
// min(kMinTextSize, font.size)) and draws it, aligned as `font.align` says
// across and `vertical` down. Clipped to the box: text never spills onto a
// neighbour. Returns the fit. Throws `origin`'s error (TextOrigin::fail) for
// characters no installed font has.
FittedText draw_text_box(cairo_t* cr, std::string_view text, const Rect& box, const FontStyle& font,
                         VerticalAlign vertical, const TextOrigin& origin);

// The fit alone, without drawing (for tests and layout decisions).
FittedText fit_text_box(std::string_view text, const Rect& box, const FontStyle& font,
                        const TextOrigin& origin);

}  // namespace dyncomic
