#include "dyncomic/render/render_surface.h"

#include <cmath>
#include <ctime>
#include <map>
#include <new>
#include <sstream>
#include <stdexcept>

#include <cairo-pdf.h>
#include <cairo-svg.h>

#include "dyncomic/common/error.h"
#include "dyncomic/common/str_cat.h"
#include "dyncomic/common/utf8.h"
#include "dyncomic/common/version.h"
#include "dyncomic/render/png_stream.h"

namespace dyncomic {
namespace {

cairo_status_t append_bytes(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

// Cairo's verdict on a drawing: memory, or what it was asked to draw (the
// template's dashes, widths and fonts) at `source`.
void check(cairo_status_t status, const char* what, const std::string& source) {
  if (status == CAIRO_STATUS_SUCCESS) return;
  if (status == CAIRO_STATUS_NO_MEMORY) throw std::bad_alloc();
  throw InputError({source, 0, 0}, str_cat(what, ": ", cairo_status_to_string(status)));
}

std::string iso_date(std::int64_t seconds) {
  const std::time_t t = static_cast<std::time_t>(seconds);
  std::tm utc{};
  gmtime_r(&t, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

std::string creator() { return str_cat("dyncomic ", version()); }

// Releases the context and the stream surface of a PDF or SVG, flushing the
// document into its stream; throws if drawing or writing failed.
void finish_stream_surface(cairo_t* cr, cairo_surface_t* surface, const char* format,
                           const std::string& source) {
  const cairo_status_t status = cairo_status(cr);
  cairo_destroy(cr);
  cairo_surface_finish(surface);
  const cairo_status_t finished = cairo_surface_status(surface);
  cairo_surface_destroy(surface);
  check(status, str_cat("drawing the ", format).c_str(), source);
  check(finished, str_cat("writing the ", format).c_str(), source);
}

std::string render_pdf(const SurfaceRequest& request, const RenderOptions& options,
                       const std::function<void(cairo_t*, int)>& paint) {
  std::string bytes;
  cairo_surface_t* surface = cairo_pdf_surface_create_for_stream(
      append_bytes, &bytes, request.page_width, request.page_height);
  const std::string date = iso_date(document_timestamp(options));
  // Cairo's PDF strings need valid UTF-8 (a file name need not be) and end
  // at a NUL: both are replaced visibly (common/utf8.h).
  if (!request.title.empty()) {
    cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_TITLE,
                                   printable_utf8(request.title).c_str());
  }
  if (!request.subject.empty()) {
    cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_SUBJECT,
                                   printable_utf8(request.subject).c_str());
  }
  cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_CREATOR, creator().c_str());
  cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_CREATE_DATE, date.c_str());
  cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_MOD_DATE, date.c_str());
  cairo_t* cr = cairo_create(surface);
  try {
    for (int page = 0; page < request.pages; ++page) {
      cairo_save(cr);
      paint(cr, page);
      cairo_restore(cr);
      cairo_show_page(cr);
    }
  } catch (...) {
    cairo_destroy(cr);
    cairo_surface_destroy(surface);
    throw;
  }
  // Outline entries: Cairo numbers them from 1 in the order they are added.
  std::vector<int> ids;
  for (const OutlineEntry& entry : request.outline) {
    const int parent = entry.parent >= 0 && entry.parent < static_cast<int>(ids.size())
                           ? ids[static_cast<std::size_t>(entry.parent)]
                           : CAIRO_PDF_OUTLINE_ROOT;
    const std::string link = str_cat("page=", std::to_string(entry.page + 1));
    ids.push_back(cairo_pdf_surface_add_outline(
        surface, parent, printable_utf8(entry.label).c_str(), link.c_str(),
        entry.parent < 0 ? CAIRO_PDF_OUTLINE_FLAG_OPEN
                         : static_cast<cairo_pdf_outline_flags_t>(0)));
  }
  finish_stream_surface(cr, surface, "PDF", request.source);
  // What Cairo cannot write (page boxes, annotations) and the drawings made
  // beforehand, qpdf adds; PDFs without any keep Cairo's bytes.
  if (request.boxes || !request.notes.empty() || !request.drawings.empty()) {
    const PageBoxes boxes = request.boxes.value_or(PageBoxes{});
    bytes =
        finish_pdf(bytes, boxes.trim, boxes.bleed, request.notes, request.drawings, request.source);
  }
  return bytes;
}

// Cairo numbers SVG surfaces ("surface149") with a counter global to the
// process; renumbering them in order of appearance makes a document's bytes
// independent of what was drawn before it.
void renumber_svg_surfaces(std::string& svg) {
  constexpr std::string_view kWord = "surface";
  std::map<std::string, std::string> names;
  std::string result;
  result.reserve(svg.size());
  std::size_t at = 0;
  while (true) {
    const std::size_t found = svg.find(kWord, at);
    if (found == std::string::npos) break;
    std::size_t end = found + kWord.size();
    while (end < svg.size() && svg[end] >= '0' && svg[end] <= '9') ++end;
    result.append(svg, at, found - at);
    if (end == found + kWord.size()) {
      result.append(kWord);
    } else {
      const std::string number = svg.substr(found + kWord.size(), end - found - kWord.size());
      auto [it, added] = names.emplace(number, std::to_string(names.size() + 1));
      result.append(kWord);
      result.append(it->second);
    }
    at = end;
  }
  result.append(svg, at, std::string::npos);
  svg = std::move(result);
}

// Puts <title> (the accessible name of the figure) just inside the root element.
void add_svg_title(std::string& svg, const std::string& title) {
  if (title.empty()) return;
  const std::size_t root = svg.find("<svg");
  const std::size_t end = root == std::string::npos ? root : svg.find('>', root);
  if (end == std::string::npos) return;
  // Valid UTF-8 without the controls XML 1.0 forbids, markup escaped: the
  // SVG stays well-formed whatever the title holds.
  std::string escaped;
  for (const char c : printable_utf8(title)) {
    switch (c) {
      case '&':
        escaped += "&amp;";
        break;
      case '<':
        escaped += "&lt;";
        break;
      case '>':
        escaped += "&gt;";
        break;
      case '"':
        escaped += "&quot;";
        break;
      default:
        escaped += c;
    }
  }
  svg.insert(end + 1, str_cat("\n<title>", escaped, "</title>"));
}

// SVG and PNG have no pages: the pages stand one below the other on one
// canvas, each painting only its own band. `scale`: device units per point.
// Should painting throw, `cr` and `surface` are released before it passes on.
void paint_stacked_page(cairo_t* cr, cairo_surface_t* surface, const SurfaceRequest& request,
                        double scale, int page, const std::function<void(cairo_t*, int)>& paint) {
  try {
    cairo_save(cr);
    cairo_scale(cr, scale, scale);
    cairo_translate(cr, 0, page * request.page_height);
    cairo_rectangle(cr, 0, 0, request.page_width, request.page_height);
    cairo_clip(cr);
    paint(cr, page);
    cairo_restore(cr);
  } catch (...) {
    cairo_destroy(cr);
    cairo_surface_destroy(surface);
    throw;
  }
}

void paint_stacked_pages(cairo_t* cr, cairo_surface_t* surface, const SurfaceRequest& request,
                         double scale, const std::function<void(cairo_t*, int)>& paint) {
  for (int page = 0; page < request.pages; ++page)
    paint_stacked_page(cr, surface, request, scale, page, paint);
}

std::string render_svg(const SurfaceRequest& request,
                       const std::function<void(cairo_t*, int)>& paint) {
  std::string bytes;
  cairo_surface_t* surface = cairo_svg_surface_create_for_stream(
      append_bytes, &bytes, request.page_width, request.page_height * request.pages);
  cairo_svg_surface_restrict_to_version(surface, CAIRO_SVG_VERSION_1_1);
  cairo_svg_surface_set_document_unit(surface, CAIRO_SVG_UNIT_PT);
  cairo_t* cr = cairo_create(surface);
  paint_stacked_pages(cr, surface, request, 1.0, paint);
  finish_stream_surface(cr, surface, "SVG", request.source);
  renumber_svg_surfaces(bytes);
  add_svg_title(bytes, request.title);
  return bytes;
}

// `what`: "a PNG" (the whole image) or "a PNG page".
[[noreturn]] void png_too_large(const RenderOptions& options, double width, double height,
                                const SurfaceRequest& request, const char* what) {
  std::ostringstream dpi;
  dpi << options.dpi;
  throw RequestError("dpi", dpi.str(),
                     str_cat(what, " of ", std::to_string(static_cast<long long>(width)), " × ",
                             std::to_string(static_cast<long long>(height)), " pixels (",
                             std::to_string(request.pages), request.pages == 1 ? " page" : " pages",
                             ") is too large; lower the resolution, show fewer frames, "
                             "or write PDF"));
}

// One page: one Cairo image, written by Cairo.
std::string render_png_page(const SurfaceRequest& request, const RenderOptions& options,
                            const std::function<void(cairo_t*, int)>& paint) {
  const double scale = options.dpi / 72.0;
  const double width = std::round(request.page_width * scale);
  const double height = std::round(request.page_height * scale);
  if (width > kMaxPngSide || height > kMaxPngSide || width * height > kMaxPngPixels)
    png_too_large(options, width, height, request, "a PNG");
  cairo_surface_t* surface = cairo_image_surface_create(
      CAIRO_FORMAT_ARGB32, static_cast<int>(width), static_cast<int>(height));
  check(cairo_surface_status(surface), "creating the PNG image", request.source);
  cairo_t* cr = cairo_create(surface);
  paint_stacked_pages(cr, surface, request, scale, paint);
  const cairo_status_t status = cairo_status(cr);
  cairo_destroy(cr);
  std::string bytes;
  const cairo_status_t written = cairo_surface_write_to_png_stream(surface, append_bytes, &bytes);
  cairo_surface_destroy(surface);
  check(status, "drawing the PNG", request.source);
  check(written, "writing the PNG", request.source);
  return bytes;
}

// Several pages: one image of them stacked, drawn and compressed a page at
// a time (PngStream), so that memory holds one page's raster, whatever the
// number of pages. Page p fills the rows from round(p H s) to
// round((p + 1) H s) (H the page height, s the scale): the rows it covers
// in the stacked picture, drawn through a device offset at the coordinates
// it has there.
std::string render_png(const SurfaceRequest& request, const RenderOptions& options,
                       const std::function<void(cairo_t*, int)>& paint) {
  if (request.pages == 1) return render_png_page(request, options, paint);
  const double scale = options.dpi / 72.0;
  const double width = std::round(request.page_width * scale);
  const double height = std::round(request.page_height * request.pages * scale);
  const double band = std::ceil(request.page_height * scale) + 1;
  if (width > kMaxPngSide || band > kMaxPngSide || width * band > kMaxPngPixels)
    png_too_large(options, width, band, request, "a PNG page");
  if (height > kMaxPngHeight) png_too_large(options, width, height, request, "a PNG");
  std::string bytes;
  PngStream png(static_cast<int>(width), static_cast<int>(height), bytes);
  int top = 0;
  for (int page = 0; page < request.pages; ++page) {
    const int bottom = page + 1 == request.pages
                           ? static_cast<int>(height)
                           : static_cast<int>(std::round(request.page_height * (page + 1) * scale));
    cairo_surface_t* surface =
        cairo_image_surface_create(CAIRO_FORMAT_ARGB32, static_cast<int>(width), bottom - top);
    check(cairo_surface_status(surface), "creating the PNG image", request.source);
    cairo_surface_set_device_offset(surface, 0, -top);
    cairo_t* cr = cairo_create(surface);
    paint_stacked_page(cr, surface, request, scale, page, paint);
    const cairo_status_t status = cairo_status(cr);
    cairo_destroy(cr);
    const bool written = status == CAIRO_STATUS_SUCCESS && png.write_rows(surface);
    cairo_surface_destroy(surface);
    check(status, "drawing the PNG", request.source);
    if (!written) throw std::bad_alloc();
    top = bottom;
  }
  if (!png.finish()) throw std::bad_alloc();
  return bytes;
}

}  // namespace

std::int64_t document_timestamp(const RenderOptions& options) {
  return options.timestamp.value_or(0);
}

std::string render_pages(const SurfaceRequest& request, const RenderOptions& options,
                         const std::function<void(cairo_t*, int)>& paint) {
  check_render_options(options);
  if (!request.drawings.empty() && options.format != OutputFormat::kPdf)
    throw std::invalid_argument("drawings made as PDF can only be placed in PDF output");
  switch (options.format) {
    case OutputFormat::kPdf:
      return render_pdf(request, options, paint);
    case OutputFormat::kSvg:
      return render_svg(request, paint);
    case OutputFormat::kPng:
      return render_png(request, options, paint);
  }
  return {};
}

}  // namespace dyncomic
