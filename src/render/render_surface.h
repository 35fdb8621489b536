// Cairo surfaces that write PDF, SVG or PNG into memory, page by page.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <cairo.h>

#include "dyncomic/document/comic_document.h"
#include "dyncomic/render/output_format.h"
#include "dyncomic/render/pdf_boxes.h"

namespace dyncomic {

// A PDF page's boxes (ISO 32000 §14.11.2) on the output page, points, y
// down from its top-left corner: TrimBox (the page as cut) and BleedBox (as
// printed, the trim plus the bleed).
struct PageBoxes {
  Rect trim, bleed;
};

struct SurfaceRequest {
  // The file named when Cairo fails to draw (the template, whose colours,
  // dashes and fonts the drawing follows).
  std::string source;
  double page_width = 0, page_height = 0;  // points
  int pages = 1;
  std::string title;  // PDF metadata (and the SVG's <title>)
  std::string subject;
  std::vector<OutlineEntry> outline;  // PDF only
  // PDF only: every page's TrimBox and BleedBox; none: all boxes are the MediaBox.
  std::optional<PageBoxes> boxes{};
  // PDF only: full texts kept as text annotations (drawn shortened).
  std::vector<PdfNote> notes{};
  // PDF only: drawings made beforehand, placed after what `paint` draws.
  std::vector<PdfDrawing> drawings{};
};

// Calls `paint(cr, page)` for every page on a fresh context whose origin is
// the page's top-left corner in points, then returns the file's bytes.
// Throws RequestError ("dpi") for a resolution out of range or a PNG that
// would exceed kMaxPngSide or kMaxPngPixels, std::bad_alloc when Cairo runs
// out of memory, and InputError at request.source when Cairo cannot draw
// what it was given, and std::invalid_argument for drawings in SVG or PNG.
std::string render_pages(const SurfaceRequest& request, const RenderOptions& options,
                         const std::function<void(cairo_t*, int)>& paint);

// The document date: options.timestamp, else 0; seconds since 1970 UTC.
std::int64_t document_timestamp(const RenderOptions& options);

}  // namespace dyncomic
