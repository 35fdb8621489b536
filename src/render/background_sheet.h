// A page of a PDF drawn under every page of a comic (a studio's letterhead,
// a storyboard sheet), through Poppler, so it stays vector in PDF and SVG.
#pragma once

#include <memory>

#include <cairo.h>

#include "dyncomic/layout/comic_template.h"

namespace dyncomic {

class BackgroundPainter {
 public:
  // Opens `sheet.pdf` and its page. Throws InputError at sheet.where when
  // the file is no PDF or lacks the page.
  explicit BackgroundPainter(const BackgroundSheet& sheet);
  ~BackgroundPainter();
  BackgroundPainter(const BackgroundPainter&) = delete;
  BackgroundPainter& operator=(const BackgroundPainter&) = delete;

  // Draws the page stretched over the rectangle (0, 0, width, height) of `cr`.
  void paint(cairo_t* cr, double width, double height) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dyncomic
