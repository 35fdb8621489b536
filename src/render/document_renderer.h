// Rendering a comic document to PDF, SVG or PNG bytes (§3.6 of DESIGN).
#pragma once

#include <string>

#include "dyncomic/layout/comic_template.h"
#include "dyncomic/layout/layout.h"
#include "dyncomic/render/comic_document.h"
#include "dyncomic/render/output_format.h"

namespace dyncomic {

// The document's pages on `layout`'s paper in `look`, as the bytes of a
// file of `options.format`:
// - PDF: one page per document page (trim + bleed), fonts embedded as
//   subsets (no Type 3), text extractable, metadata (title, creator,
//   dates) and the document's outline;
// - SVG and PNG: all pages one under another on one canvas (PNG at
//   options.dpi: round(width × dpi / 72) × round(height × pages × dpi / 72)
//   pixels).
// Same inputs, same bytes. Throws InputError for text no installed font can
// draw (naming its origin), an unreadable background sheet (at the
// template's line), or a PNG too large for one image.
std::string render_document(const ComicDocument& document, const Layout& layout,
                            const ComicTemplate& look, const RenderOptions& options);

}  // namespace dyncomic
