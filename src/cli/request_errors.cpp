// The library's request fields as the command line's options: the one place
// where a RequestError becomes a message about the command line.
#include <map>
#include <string_view>
#include <utility>

#include "dyncomic/cli/commands.h"

namespace dyncomic::cli {
namespace {

// What the user typed, by field (name_option_values).
std::map<std::string, std::string>& given_values() {
  static std::map<std::string, std::string> values;
  return values;
}

}  // namespace

void name_option_values(std::initializer_list<std::pair<std::string, std::string>> given) {
  for (const auto& [field, text] : given)
    if (!text.empty()) given_values()[field] = text;
}

std::string option_for_field(const std::string& field) {
  // Library field → the option that sets it. A field without an option here
  // is printed as the library names it.
  static constexpr std::pair<std::string_view, std::string_view> kOptions[] = {
      {"frames", "--frames"},
      {"format", "--input-format"},
      {"fps", "--fps"},
      {"animation", "--animation"},
      {"skeleton", "--skeleton"},
      {"array", "--array"},
      {"panels", "--panels"},
      {"threshold", "--threshold"},
      {"timebar_width", "--timebar"},
      {"page", "--page"},
      {"page_size", "--page"},
      {"width", "--width"},
      {"panel_height", "--height"},
      {"dpi", "--dpi"},
      {"title", "--title"},
      {"floor_map", "--floor-map"},
      {"sort", "--sort"},
      {"group_by", "--group-by"},
      {"cut", "--cut"},
      {"timecode_fps", "--timecode-fps"},
      {"timecode_start", "--timecode-start"},
      {"panels_only", "--panels-only"},
      {"preferred_frames", "--notes-cut"},
  };
  for (const auto& [known, option] : kOptions)
    if (known == field) return std::string(option);
  return field;
}

std::string describe_request_error(const RequestError& error) {
  std::string option = option_for_field(error.field());
  const auto given = given_values().find(error.field());
  const std::string value = given != given_values().end() ? given->second : error.value();
  if (!value.empty()) option += " " + value;
  return option + ": " + error.message();
}

std::string describe_input_error(const InputError& error) {
  if (error.remedy_field().empty()) return error.what();
  return std::string(error.what()) + " (" + option_for_field(error.remedy_field()) + ")";
}

}  // namespace dyncomic::cli
