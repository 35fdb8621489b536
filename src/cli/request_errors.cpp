// The library's request fields as the command line's options.
#include <string_view>
#include <utility>

#include "dyncomic/cli/commands.h"

namespace dyncomic::cli {

std::string describe_request_error(const RequestError& error) {
  // Library field → the option that sets it. A field without an option here
  // is printed as the library names it.
  static constexpr std::pair<std::string_view, std::string_view> kOptions[] = {
      {"frames", "--frames"},       {"format", "--input-format"}, {"fps", "--fps"},
      {"animation", "--animation"}, {"skeleton", "--skeleton"},   {"array", "--array"},
  };
  std::string option = error.field();
  for (const auto& [field, name] : kOptions)
    if (field == error.field()) option = name;
  if (!error.value().empty()) option += " " + error.value();
  return option + ": " + error.message();
}

}  // namespace dyncomic::cli
