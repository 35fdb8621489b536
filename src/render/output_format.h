// Output formats and the options every renderer takes.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace dyncomic {

enum class OutputFormat { kPdf, kSvg, kPng };

// The format a file name asks for by its extension (.pdf, .svg, .png, in any
// case); nullopt for others and for "-" (standard output).
std::optional<OutputFormat> output_format_for_path(std::string_view path);

// "pdf", "svg", "png" (any case) → the format; nullopt otherwise.
std::optional<OutputFormat> parse_output_format(std::string_view name);

struct RenderOptions {
  OutputFormat format = OutputFormat::kPdf;
  double dpi = 150;     // PNG only: pixels per inch
  // The document's date (PDF CreationDate/ModDate), seconds since 1970 UTC.
  // $SOURCE_DATE_EPOCH, when set, wins; without either the date is
  // 1970-01-01, so that output depends on nothing but its inputs.
  std::optional<std::int64_t> timestamp;
};

// Limits of PNG output: Cairo's image surfaces stop at 32767 pixels a side,
// and 120 megapixels (480 MB while drawing; three A4 pages at 600 dpi) is
// more than any preview needs. PDF has no such limit.
inline constexpr int kMaxPngSide = 32767;
inline constexpr double kMaxPngPixels = 120e6;
inline constexpr double kMinDpi = 10, kMaxDpi = 2400;

}  // namespace dyncomic
