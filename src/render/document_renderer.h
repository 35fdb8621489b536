// Drawing a finished document (document/comic_document.h) as PDF, SVG or
// PNG bytes.
#pragma once

#include <span>
#include <string>

#include "dyncomic/document/comic_document.h"
#include "dyncomic/layout/comic_template.h"
#include "dyncomic/render/output_format.h"

namespace dyncomic {

// The document's pages in `look`, as the bytes of a file of `options.format`:
// - PDF: one page per document page (document.width × height, the trim
//   page plus bleed), fonts embedded as subsets (no Type 3), text
//   extractable, metadata (title, subject, creator, dates) and the outline;
// - SVG and PNG: all pages one under another on one canvas (PNG at
//   options.dpi: round(width × dpi / 72) × round(height × pages × dpi / 72)
//   pixels).
// Every page: the template's page colour and background sheet, the header
// and footer, a figure title, a time axis's links, the panels (picture,
// frame, caption), the time axis. Same inputs, same bytes. Throws the
// error of a text's origin (InputError at a file, RequestError naming a
// field) for text no installed font can draw, InputError for an unreadable
// background sheet (at the template's line), RequestError ("dpi") for a PNG
// too large for one image. A document with drawings (DocumentPage::drawings)
// can be drawn as PDF only (std::invalid_argument otherwise).
std::string render_document(const ComicDocument& document, const ComicTemplate& look,
                            const RenderOptions& options);

// `panels` (their rectangles on a page, points) drawn in `look` as a PDF of
// one page, the page's rectangle `box` (which holds the panels' frames
// whole), with `subject` as its subject and no date: a drawing for
// DocumentPage::drawings, made on any thread. Same inputs, same bytes.
std::string render_panels_pdf(std::span<const PanelContent> panels, const Rect& box,
                              const ComicTemplate& look, const std::string& subject);

// Whether `pdf` is such a drawing of `box`'s size and subject `subject`,
// as is_pdf_drawing reads it (a cache entry that is not is drawn again).
bool is_panels_pdf(std::string_view pdf, const Rect& box, const std::string& subject);

}  // namespace dyncomic
