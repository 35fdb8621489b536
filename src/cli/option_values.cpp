#include "dyncomic/cli/option_values.h"

#include "dyncomic/cli/commands.h"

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

FloorMapMode floor_map_mode(const std::string& text) {
  if (text == "on") return FloorMapMode::kOn;
  if (text == "off") return FloorMapMode::kOff;
  return FloorMapMode::kAuto;
}

}  // namespace dyncomic::cli
