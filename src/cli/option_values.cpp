#include "dyncomic/cli/option_values.h"

#include <cerrno>
#include <cstring>
#include <fstream>

#include "dyncomic/cli/commands.h"
#include "dyncomic/compose/cut_ranges.h"

namespace dyncomic::cli {

double length_option(const std::string& option, const std::string& text) {
  if (const auto points = parse_length(text)) return *points;
  throw UsageError(option + ": " + length_problem(text));
}

PageSize page_size_option(const std::string& option, const std::string& text) {
  try {
    return parse_page_size(text);
  } catch (const RequestError& e) {
    throw UsageError(option + ": " + e.message());
  }
}

std::vector<FrameRange> cut_option(const std::string& text) {
  if (!text.starts_with('@')) return parse_cut_ranges(text);
  const std::string path = text.substr(1);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({path, 0, 0}, std::string("cannot open: ") + std::strerror(errno));
  // Read at most one byte past the bound, so /dev/zero is refused, not read.
  std::string content(kMaxCutFileBytes + 1, '\0');
  in.read(content.data(), static_cast<std::streamsize>(content.size()));
  if (in.bad()) throw InputError({path, 0, 0}, "cannot read");
  content.resize(static_cast<std::size_t>(in.gcount()));
  if (content.size() > kMaxCutFileBytes)
    throw InputError({path, 0, 0}, "larger than a plan file can be (" +
                                       std::to_string(kMaxCutFileBytes) + " bytes)");
  return parse_cut_ranges(content, path);
}

FloorMapMode floor_map_mode(const std::string& text) {
  if (text == "on") return FloorMapMode::kOn;
  if (text == "off") return FloorMapMode::kOff;
  return FloorMapMode::kAuto;
}

}  // namespace dyncomic::cli
