#include "dyncomic/cli/option_values.h"

#include "dyncomic/cli/commands.h"

namespace dyncomic::cli {

double length_option(const std::string& option, const std::string& text) {
  try {
    return parse_length_or_throw(text, {option, 0, 0});
  } catch (const InputError& e) {
    throw UsageError(e.what());
  }
}

PageSize page_size_option(const std::string& option, const std::string& text) {
  try {
    return parse_page_size(text, {option, 0, 0});
  } catch (const InputError& e) {
    throw UsageError(e.what());
  }
}

}  // namespace dyncomic::cli
