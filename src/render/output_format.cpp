#include "dyncomic/render/output_format.h"

#include <algorithm>
#include <cctype>
#include <sstream>
#include <string>
#include <sys/stat.h>

#include "dyncomic/common/ascii.h"
#include "dyncomic/common/error.h"

namespace dyncomic {

std::optional<OutputFormat> parse_output_format(std::string_view name) {
  const std::string lower = ascii_lower(name);
  if (lower == "pdf") return OutputFormat::kPdf;
  if (lower == "svg") return OutputFormat::kSvg;
  if (lower == "png") return OutputFormat::kPng;
  return std::nullopt;
}

std::optional<OutputFormat> choose_output_format(std::string_view path,
                                                 std::string_view requested) {
  if (!requested.empty()) return parse_output_format(requested);
  if (path == "-") return OutputFormat::kPdf;
  return output_format_for_path(path);
}

std::optional<std::int64_t> file_timestamp(const std::string& path) {
  struct stat info {};
  if (path.empty() || path == "-" || ::stat(path.c_str(), &info) != 0) return std::nullopt;
  return static_cast<std::int64_t>(info.st_mtime);
}

void check_render_options(const RenderOptions& options) {
  if (!(options.dpi >= kMinDpi && options.dpi <= kMaxDpi)) {
    std::ostringstream value;
    value << options.dpi;
    std::ostringstream range;
    range << "expected " << kMinDpi << " to " << kMaxDpi << " pixels per inch";
    throw RequestError("dpi", value.str(), range.str());
  }
}

std::optional<OutputFormat> output_format_for_path(std::string_view path) {
  const std::size_t slash = path.find_last_of('/');
  const std::string_view name = slash == std::string_view::npos ? path : path.substr(slash + 1);
  const std::size_t dot = name.find_last_of('.');
  if (dot == std::string_view::npos || dot == 0) return std::nullopt;
  return parse_output_format(name.substr(dot + 1));
}

}  // namespace dyncomic
