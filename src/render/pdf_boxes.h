// Finishing a PDF Cairo wrote: what Cairo cannot say, written into it with
// qpdf — page boxes (TrimBox, BleedBox), text annotations, and drawings made
// beforehand (on other threads, or kept in a cache) placed on its pages.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "dyncomic/page/rect.h"

namespace dyncomic {

// A note kept in the PDF as a text annotation (ISO 32000 §12.5.6.4): the
// full text of something the page shows shortened, over `box` (on the
// output page, points, y down from its top-left corner) with an empty
// appearance, so it draws nothing over the page.
struct PdfNote {
  int page = 0;  // 0-based
  Rect box;
  std::string text;  // UTF-8
};

// A drawing made beforehand as a one-page PDF, its page exactly `box` (on
// the output page, points, y down from its top-left corner) in size: placed
// there as a form XObject (ISO 32000 §8.10), after everything Cairo drew on
// the page, its streams copied as they are (no second compression).
// `pdf` must outlive finish_pdf.
struct PdfDrawing {
  int page = 0;  // 0-based
  Rect box;
  std::string_view pdf;
};

// Whether `pdf` is a drawing finish_pdf can place: a PDF whose structure
// qpdf reads without repair, of one page `width` × `height` points with one
// content stream, and `subject` as its document subject (a cache entry's
// key: a foreign entry is not taken). Its streams are not decoded: a cache
// checks its entries' bytes itself.
bool is_pdf_drawing(std::string_view pdf, double width, double height, std::string_view subject);

// `pdf` with every page's TrimBox set to `trim` and BleedBox to `bleed`
// (output-page rectangles, y down; the page height turns them into PDF
// space) unless both are empty, `notes` added as annotations and
// `drawings` placed. The file
// is rewritten with a deterministic /ID (a digest of its contents), so the
// same input gives the same bytes; its metadata and outline are kept.
// Throws InputError at `source` if qpdf cannot read or write it, or a
// drawing is not one (is_pdf_drawing).
std::string finish_pdf(const std::string& pdf, const Rect& trim, const Rect& bleed,
                       const std::vector<PdfNote>& notes, const std::vector<PdfDrawing>& drawings,
                       const std::string& source);

}  // namespace dyncomic
