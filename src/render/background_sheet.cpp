#include "dyncomic/render/background_sheet.h"

#include <filesystem>

#include <poppler.h>

#include "dyncomic/common/error.h"
#include "dyncomic/common/str_cat.h"

namespace dyncomic {

struct BackgroundPainter::Impl {
  PopplerDocument* document = nullptr;
  PopplerPage* page = nullptr;
  double width = 0, height = 0;  // points
};

BackgroundPainter::BackgroundPainter(const BackgroundSheet& sheet)
    : impl_(std::make_unique<Impl>()) {
  GError* error = nullptr;
  std::error_code no_folder;  // no current folder: the path as given
  std::filesystem::path path = std::filesystem::absolute(sheet.pdf, no_folder);
  if (no_folder) path = sheet.pdf;
  const std::string absolute = path.string();
  gchar* uri = g_filename_to_uri(absolute.c_str(), nullptr, &error);
  if (uri != nullptr) {
    impl_->document = poppler_document_new_from_file(uri, nullptr, &error);
    g_free(uri);
  }
  if (impl_->document == nullptr) {
    const std::string reason = error != nullptr ? error->message : "unknown error";
    if (error != nullptr) g_error_free(error);
    throw InputError(sheet.where,
                     str_cat("cannot read the background PDF ", sheet.pdf, ": ", reason));
  }
  const int pages = poppler_document_get_n_pages(impl_->document);
  if (sheet.page > pages) {
    g_object_unref(impl_->document);
    throw InputError(sheet.where, str_cat("the background PDF ", sheet.pdf, " has ",
                                          std::to_string(pages), " page", pages == 1 ? "" : "s",
                                          ", no page ", std::to_string(sheet.page)));
  }
  impl_->page = poppler_document_get_page(impl_->document, sheet.page - 1);
  poppler_page_get_size(impl_->page, &impl_->width, &impl_->height);
}

BackgroundPainter::~BackgroundPainter() {
  if (impl_->page != nullptr) g_object_unref(impl_->page);
  if (impl_->document != nullptr) g_object_unref(impl_->document);
}

void BackgroundPainter::paint(cairo_t* cr, double width, double height) const {
  if (impl_->width <= 0 || impl_->height <= 0) return;
  cairo_save(cr);
  cairo_rectangle(cr, 0, 0, width, height);
  cairo_clip(cr);
  cairo_scale(cr, width / impl_->width, height / impl_->height);
  // For printing: Poppler leaves out annotations meant for the screen.
  poppler_page_render_for_printing(impl_->page, cr);
  cairo_restore(cr);
}

}  // namespace dyncomic
