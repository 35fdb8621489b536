// Output formats and the options every renderer takes.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace dyncomic {

enum class OutputFormat { kPdf, kSvg, kPng };

// The format a file name asks for by its extension (.pdf, .svg, .png, in any
// case); nullopt for others and for "-" (standard output).
std::optional<OutputFormat> output_format_for_path(std::string_view path);

// "pdf", "svg", "png" (any case) → the format; nullopt otherwise.
std::optional<OutputFormat> parse_output_format(std::string_view name);

// The format to write: `requested` ("pdf", "svg", "png"; from a --format
// option) when not empty, else the one `path`'s extension names, else PDF
// for standard output ("-"). nullopt when `requested` is no format or the
// extension is none of the three (the caller reports the usage error).
std::optional<OutputFormat> choose_output_format(std::string_view path, std::string_view requested);

// The modification time of the file at `path` (seconds since 1970), as a
// document date that depends on the input only; nullopt for "-" or when
// the file cannot be examined.
std::optional<std::int64_t> file_timestamp(const std::string& path);

struct RenderOptions {
  OutputFormat format = OutputFormat::kPdf;
  double dpi = 150;  // PNG only: pixels per inch
  // The document's date (PDF CreationDate/ModDate), seconds since 1970 UTC;
  // without it 1970-01-01, so that output depends on nothing but its
  // inputs. The library reads no environment: the command line sets it from
  // $SOURCE_DATE_EPOCH, else from the motion file's modification time.
  std::optional<std::int64_t> timestamp;
};

// Limits of PNG output, per page (pages are drawn one at a time, each on
// its own Cairo image, and stacked into one PNG as they are compressed):
// Cairo's image surfaces stop at 32767 pixels a side, and 120 megapixels
// (480 MB while drawing; an A4 page at 1,200 dpi is 140) is more than any
// page needs. In all, at most 2^31 - 1 rows, the most a PNG may have. PDF
// has no such limit.
inline constexpr int kMaxPngSide = 32767;
inline constexpr double kMaxPngPixels = 120e6;
inline constexpr double kMaxPngHeight = 2147483647.0;
inline constexpr double kMinDpi = 10, kMaxDpi = 2400;

// Throws RequestError ("dpi") unless kMinDpi <= options.dpi <= kMaxDpi.
void check_render_options(const RenderOptions& options);

}  // namespace dyncomic
