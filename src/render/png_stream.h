// A PNG written a band of rows at a time (libpng), for images too tall to
// hold at once: a comic's pages stacked, each drawn on its own Cairo image
// and compressed before the next is drawn.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include <cairo.h>

namespace dyncomic {

class PngStream {
 public:
  // An 8-bit RGBA image of width × height pixels, its bytes appended to
  // `out`. Throws std::bad_alloc when libpng cannot start.
  PngStream(int width, int height, std::string& out);
  ~PngStream();
  PngStream(const PngStream&) = delete;
  PngStream& operator=(const PngStream&) = delete;

  // The next rows: every row of `band`, a Cairo ARGB32 image `width` wide
  // (premultiplied, as Cairo keeps it; written unpremultiplied, as Cairo's
  // own PNG writer writes it). False when libpng failed (out of memory).
  bool write_rows(cairo_surface_t* band);

  // Ends the image after its last row. False when libpng failed.
  bool finish();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dyncomic
