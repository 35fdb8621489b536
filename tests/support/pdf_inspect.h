// Reading produced PDFs back for the render tests, through Poppler (glib) and
// the poppler-utils / qpdf command-line tools.
#pragma once

#include <string>
#include <vector>

#include "dyncomic/layout/color.h"
#include "dyncomic/page/rect.h"

namespace dyncomic::testing {

struct PdfCharBox {
  std::string text;  // one character (UTF-8)
  Rect box;          // points, y down
};

struct PdfPageInfo {
  double width = 0, height = 0;   // points
  std::string text;               // all text on the page (UTF-8)
  std::vector<PdfCharBox> chars;  // every character and where it is drawn
};

struct PdfInfo {
  std::vector<PdfPageInfo> pages;
  std::string title, creator;
  long long creation_date = -1;      // seconds since 1970
  std::vector<std::string> outline;  // every entry's title, depth first
};

// Parses `pdf` (bytes). Fails the test (and returns empty) when Poppler cannot.
PdfInfo read_pdf(const std::string& pdf);

// Fraction of the pixels inside `rect` (points) of page `page`, rasterised
// by Poppler at `dpi`, that differ clearly (by more than 48 of 255 in some
// channel) from `background` (0xRRGGBB).
double ink_fraction(const std::string& pdf, int page, const Rect& rect, unsigned background,
                    double dpi = 60);

// Every page of a PDF rasterised once (by Poppler), for many ink checks.
class PdfRaster {
 public:
  PdfRaster(const std::string& pdf, double dpi);
  ~PdfRaster();
  PdfRaster(const PdfRaster&) = delete;
  PdfRaster& operator=(const PdfRaster&) = delete;

  int pages() const { return static_cast<int>(images_.size()); }
  // As ink_fraction(), on page `page`.
  double ink(int page, const Rect& rect, unsigned background) const;
  // Fraction of the pixels of page `page` that differ by more than
  // `threshold` (of 255) in some channel from those of `other`'s page
  // `page` (1 where the sizes differ).
  double difference(const PdfRaster& other, int page, int threshold) const;

 private:
  double scale_;
  std::vector<void*> images_;  // cairo_surface_t*
};

// 0xRRGGBB of a template colour (its alpha ignored), for ink_fraction's background.
unsigned rgb(const Color& c);

// `s` without blanks: Poppler's text extraction splits lines its own way.
std::string squeeze(const std::string& s);

// Writes `bytes` to a fresh file in the temporary folder; returns its path.
std::string write_temp_file(const std::string& bytes, const std::string& suffix);

struct ToolResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};
// Runs a shell command line (the tests build it from fixed tool names and temp paths).
ToolResult run_tool(const std::string& command_line);

// Whether `tool` (qpdf, pdffonts, rsvg-convert) is on the PATH; a test
// failure when it is not, since the suite needs every tool of
// .ci/debian-packages: a check never passes by being left out.
bool expect_tool(const std::string& tool);

// The fonts pdffonts lists: {name, type, embedded}.
struct PdfFont {
  std::string name, type;
  bool embedded = false;
};
std::vector<PdfFont> pdf_fonts(const std::string& pdf_path);

}  // namespace dyncomic::testing
