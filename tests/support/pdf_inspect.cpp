#include "support/pdf_inspect.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

#include <cairo.h>
#include <gtest/gtest.h>
#include <poppler.h>

namespace dyncomic::testing {
namespace {

struct PopplerDoc {
  PopplerDocument* doc = nullptr;
  GBytes* bytes = nullptr;
  explicit PopplerDoc(const std::string& pdf) {
    bytes = g_bytes_new(pdf.data(), pdf.size());
    GError* error = nullptr;
    doc = poppler_document_new_from_bytes(bytes, nullptr, &error);
    if (doc == nullptr) {
      ADD_FAILURE() << "Poppler cannot read the PDF: " << (error ? error->message : "?");
      if (error) g_error_free(error);
    }
  }
  ~PopplerDoc() {
    if (doc) g_object_unref(doc);
    g_bytes_unref(bytes);
  }
};

void walk_outline(PopplerIndexIter* iter, std::vector<std::string>& out) {
  if (iter == nullptr) return;
  do {
    PopplerAction* action = poppler_index_iter_get_action(iter);
    if (action != nullptr) {
      if (action->any.title != nullptr) out.emplace_back(action->any.title);
      poppler_action_free(action);
    }
    PopplerIndexIter* child = poppler_index_iter_get_child(iter);
    if (child != nullptr) {
      walk_outline(child, out);
      poppler_index_iter_free(child);
    }
  } while (poppler_index_iter_next(iter));
}

}  // namespace

PdfInfo read_pdf(const std::string& pdf) {
  PdfInfo info;
  PopplerDoc document(pdf);
  if (document.doc == nullptr) {
    ADD_FAILURE() << "Poppler cannot open the PDF (" << pdf.size() << " bytes)";
    return info;
  }
  if (gchar* t = poppler_document_get_title(document.doc)) {
    info.title = t;
    g_free(t);
  }
  if (gchar* c = poppler_document_get_creator(document.doc)) {
    info.creator = c;
    g_free(c);
  }
  info.creation_date = static_cast<long long>(poppler_document_get_creation_date(document.doc));
  const int pages = poppler_document_get_n_pages(document.doc);
  for (int i = 0; i < pages; ++i) {
    PopplerPage* page = poppler_document_get_page(document.doc, i);
    PdfPageInfo p;
    poppler_page_get_size(page, &p.width, &p.height);
    gchar* text = poppler_page_get_text(page);
    p.text = text ? text : "";
    PopplerRectangle* rects = nullptr;
    guint count = 0;
    if (poppler_page_get_text_layout(page, &rects, &count) && text != nullptr) {
      // One rectangle per character of the text, in order (line breaks included).
      const char* cursor = text;
      for (guint k = 0; k < count && *cursor != '\0'; ++k) {
        const char* next = g_utf8_next_char(cursor);
        const std::string ch(cursor, static_cast<std::size_t>(next - cursor));
        cursor = next;
        if (ch == "\n" || ch == " ") continue;
        const PopplerRectangle& r = rects[k];
        p.chars.push_back({ch, {r.x1, r.y1, r.x2 - r.x1, r.y2 - r.y1}});
      }
      g_free(rects);
    }
    g_free(text);
    info.pages.push_back(std::move(p));
    g_object_unref(page);
  }
  PopplerIndexIter* iter = poppler_index_iter_new(document.doc);
  if (iter != nullptr) {
    walk_outline(iter, info.outline);
    poppler_index_iter_free(iter);
  }
  return info;
}

double ink_fraction(const std::string& pdf, int page_index, const Rect& rect, unsigned background,
                    double dpi) {
  PopplerDoc document(pdf);
  if (document.doc == nullptr) return 0;
  PopplerPage* page = poppler_document_get_page(document.doc, page_index);
  if (page == nullptr) {
    ADD_FAILURE() << "no page " << page_index;
    return 0;
  }
  const double scale = dpi / 72.0;
  const int w = static_cast<int>(rect.w * scale), h = static_cast<int>(rect.h * scale);
  if (w <= 0 || h <= 0) return 0;
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h);
  cairo_t* cr = cairo_create(surface);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_scale(cr, scale, scale);
  cairo_translate(cr, -rect.x, -rect.y);
  poppler_page_render_for_printing(page, cr);
  cairo_destroy(cr);
  cairo_surface_flush(surface);
  const unsigned char* data = cairo_image_surface_get_data(surface);
  const int stride = cairo_image_surface_get_stride(surface);
  const int br = (background >> 16) & 0xFF, bg = (background >> 8) & 0xFF, bb = background & 0xFF;
  long inked = 0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const unsigned char* px = data + y * stride + 4 * x;  // B G R X
      if (std::abs(px[2] - br) > 48 || std::abs(px[1] - bg) > 48 || std::abs(px[0] - bb) > 48)
        ++inked;
    }
  }
  cairo_surface_destroy(surface);
  g_object_unref(page);
  return static_cast<double>(inked) / (static_cast<double>(w) * h);
}

PdfRaster::PdfRaster(const std::string& pdf, double dpi) : scale_(dpi / 72.0) {
  PopplerDoc document(pdf);
  if (document.doc == nullptr) {
    ADD_FAILURE() << "Poppler cannot open the PDF (" << pdf.size() << " bytes)";
    return;
  }
  for (int i = 0; i < poppler_document_get_n_pages(document.doc); ++i) {
    PopplerPage* page = poppler_document_get_page(document.doc, i);
    double w = 0, h = 0;
    poppler_page_get_size(page, &w, &h);
    cairo_surface_t* surface =
        cairo_image_surface_create(CAIRO_FORMAT_RGB24, static_cast<int>(std::ceil(w * scale_)),
                                   static_cast<int>(std::ceil(h * scale_)));
    cairo_t* cr = cairo_create(surface);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    cairo_scale(cr, scale_, scale_);
    poppler_page_render_for_printing(page, cr);
    cairo_destroy(cr);
    cairo_surface_flush(surface);
    images_.push_back(surface);
    g_object_unref(page);
  }
}

PdfRaster::~PdfRaster() {
  for (void* image : images_) cairo_surface_destroy(static_cast<cairo_surface_t*>(image));
}

double PdfRaster::ink(int page, const Rect& rect, unsigned background) const {
  auto* surface = static_cast<cairo_surface_t*>(images_.at(static_cast<std::size_t>(page)));
  const int width = cairo_image_surface_get_width(surface),
            height = cairo_image_surface_get_height(surface);
  const int x0 = std::clamp(static_cast<int>(std::ceil(rect.x * scale_)), 0, width);
  const int y0 = std::clamp(static_cast<int>(std::ceil(rect.y * scale_)), 0, height);
  const int x1 = std::clamp(static_cast<int>((rect.x + rect.w) * scale_), 0, width);
  const int y1 = std::clamp(static_cast<int>((rect.y + rect.h) * scale_), 0, height);
  if (x1 <= x0 || y1 <= y0) return 0;
  const unsigned char* data = cairo_image_surface_get_data(surface);
  const int stride = cairo_image_surface_get_stride(surface);
  const int br = (background >> 16) & 0xFF, bg = (background >> 8) & 0xFF, bb = background & 0xFF;
  long inked = 0;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      const unsigned char* px = data + y * stride + 4 * x;
      if (std::abs(px[2] - br) > 48 || std::abs(px[1] - bg) > 48 || std::abs(px[0] - bb) > 48)
        ++inked;
    }
  }
  return static_cast<double>(inked) / (static_cast<double>(x1 - x0) * (y1 - y0));
}

double PdfRaster::difference(const PdfRaster& other, int page, int threshold) const {
  auto* a = static_cast<cairo_surface_t*>(images_.at(static_cast<std::size_t>(page)));
  auto* b = static_cast<cairo_surface_t*>(other.images_.at(static_cast<std::size_t>(page)));
  const int width = cairo_image_surface_get_width(a), height = cairo_image_surface_get_height(a);
  if (width != cairo_image_surface_get_width(b) || height != cairo_image_surface_get_height(b))
    return 1;
  const unsigned char* pa = cairo_image_surface_get_data(a);
  const unsigned char* pb = cairo_image_surface_get_data(b);
  const int stride = cairo_image_surface_get_stride(a);
  long differing = 0;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const unsigned char* u = pa + y * stride + 4 * x;
      const unsigned char* v = pb + y * stride + 4 * x;
      if (std::abs(u[0] - v[0]) > threshold || std::abs(u[1] - v[1]) > threshold ||
          std::abs(u[2] - v[2]) > threshold)
        ++differing;
    }
  return static_cast<double>(differing) / (static_cast<double>(width) * height);
}

std::string write_temp_file(const std::string& bytes, const std::string& suffix) {
  static int counter = 0;
  const std::filesystem::path path = std::filesystem::temp_directory_path() /
                                     ("dyncomic-render-test-" + std::to_string(::getpid()) + "-" +
                                      std::to_string(counter++) + suffix);
  std::ofstream(path, std::ios::binary) << bytes;
  return path.string();
}

ToolResult run_tool(const std::string& command_line) {
  ToolResult result;
  FILE* pipe = ::popen((command_line + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return result;
  char buffer[4096];
  std::size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) result.output.append(buffer, n);
  const int status = ::pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

bool expect_tool(const std::string& tool) {
  const bool found = run_tool("command -v " + tool + " >/dev/null").exit_code == 0;
  if (!found) {
    ADD_FAILURE() << tool << " is missing: the tests need it (.ci/debian-packages; run "
                  << ".ci/install-deps)";
  }
  return found;
}

std::vector<PdfFont> pdf_fonts(const std::string& pdf_path) {
  std::vector<PdfFont> fonts;
  const ToolResult listed = run_tool("pdffonts '" + pdf_path + "'");
  EXPECT_EQ(listed.exit_code, 0) << listed.output;
  std::istringstream lines(listed.output);
  std::string line;
  // name type encoding emb sub uni object ID; the type may have spaces
  // ("CID Type 0C"), so split on the header's column positions.
  std::size_t type_at = 0, encoding_at = 0, emb_at = 0;
  bool body = false;
  while (std::getline(lines, line)) {
    if (line.starts_with("name ")) {
      type_at = line.find("type");
      encoding_at = line.find("encoding");
      emb_at = line.find("emb");
      continue;
    }
    if (line.starts_with("----")) {
      body = true;
      continue;
    }
    if (!body || line.size() < emb_at + 3) continue;
    const auto trim = [](std::string s) {
      while (!s.empty() && s.back() == ' ') s.pop_back();
      return s;
    };
    fonts.push_back({trim(line.substr(0, type_at)),
                     trim(line.substr(type_at, encoding_at - type_at)),
                     line.substr(emb_at, 3) == "yes"});
  }
  return fonts;
}

unsigned rgb(const Color& c) {
  const auto byte = [](double v) { return static_cast<unsigned>(std::lround(v * 255)); };
  return (byte(c.r) << 16) | (byte(c.g) << 8) | byte(c.b);
}

std::string squeeze(const std::string& s) {
  std::string out;
  for (const char c : s)
    if (c != ' ' && c != '\n' && c != '\t') out += c;
  return out;
}

}  // namespace dyncomic::testing
