#include "dyncomic/render/png_stream.h"

#include <csetjmp>
#include <new>
#include <png.h>
#include <vector>

namespace dyncomic {
namespace {

void append(png_structp png, png_bytep data, png_size_t length) {
  auto* out = static_cast<std::string*>(png_get_io_ptr(png));
  try {
    out->append(reinterpret_cast<const char*>(data), length);
  } catch (const std::bad_alloc&) {
    png_error(png, "out of memory");  // longjmps to the call's guard
  }
}

void flush(png_structp) {}

// libpng reports errors by longjmp to the png_jmpbuf set here: `call` runs
// inside the guard and holds nothing that needs destroying.
template <typename Call>
bool guarded(png_structp png, const Call& call) {
  if (setjmp(png_jmpbuf(png))) return false;
  call();
  return true;
}

}  // namespace

struct PngStream::Impl {
  png_structp png = nullptr;
  png_infop info = nullptr;
  int width = 0;
  std::vector<png_byte> row;
};

PngStream::PngStream(int width, int height, std::string& out) : impl_(std::make_unique<Impl>()) {
  impl_->width = width;
  impl_->row.resize(static_cast<std::size_t>(width) * 4);
  impl_->png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (impl_->png) impl_->info = png_create_info_struct(impl_->png);
  const bool started =
      impl_->info && guarded(impl_->png, [&] {
        png_set_write_fn(impl_->png, &out, append, flush);
        png_set_IHDR(impl_->png, impl_->info, static_cast<png_uint_32>(width),
                     static_cast<png_uint_32>(height), 8, PNG_COLOR_TYPE_RGB_ALPHA,
                     PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
        png_write_info(impl_->png, impl_->info);
      });
  if (!started) {
    png_destroy_write_struct(&impl_->png, &impl_->info);
    throw std::bad_alloc();
  }
}

PngStream::~PngStream() { png_destroy_write_struct(&impl_->png, &impl_->info); }

bool PngStream::write_rows(cairo_surface_t* band) {
  cairo_surface_flush(band);
  const unsigned char* const data = cairo_image_surface_get_data(band);
  const int stride = cairo_image_surface_get_stride(band);
  const int rows = cairo_image_surface_get_height(band);
  png_byte* const row = impl_->row.data();
  for (int y = 0; y < rows; ++y) {
    const auto* pixels = reinterpret_cast<const std::uint32_t*>(data + y * stride);
    for (int x = 0; x < impl_->width; ++x) {
      // Cairo's unpremultiply_data, so the bytes are those Cairo writes.
      const std::uint32_t pixel = pixels[x];
      const std::uint32_t alpha = pixel >> 24;
      png_byte* const out = row + 4 * x;
      if (alpha == 0) {
        out[0] = out[1] = out[2] = out[3] = 0;
      } else {
        out[0] = static_cast<png_byte>((((pixel >> 16) & 0xff) * 255 + alpha / 2) / alpha);
        out[1] = static_cast<png_byte>((((pixel >> 8) & 0xff) * 255 + alpha / 2) / alpha);
        out[2] = static_cast<png_byte>(((pixel & 0xff) * 255 + alpha / 2) / alpha);
        out[3] = static_cast<png_byte>(alpha);
      }
    }
    if (!guarded(impl_->png, [&] { png_write_row(impl_->png, row); })) return false;
  }
  return true;
}

bool PngStream::finish() {
  return guarded(impl_->png, [&] { png_write_end(impl_->png, impl_->info); });
}

}  // namespace dyncomic
