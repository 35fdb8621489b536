// Finishing a PDF Cairo wrote: what Cairo cannot say, written into it with
// qpdf — page boxes (TrimBox, BleedBox) and text annotations.
#pragma once

#include <string>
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

// `pdf` with every page's TrimBox set to `trim` and BleedBox to `bleed`
// (output-page rectangles, y down; the page height turns them into PDF
// space) unless both are empty, and `notes` added as annotations. The file
// is rewritten with a deterministic /ID (a digest of its contents), so the
// same input gives the same bytes; its metadata and outline are kept.
// Throws InputError at `source` if qpdf cannot read or write it.
std::string finish_pdf(const std::string& pdf, const Rect& trim, const Rect& bleed,
                       const std::vector<PdfNote>& notes, const std::string& source);

}  // namespace dyncomic
