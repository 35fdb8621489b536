// The pages' packed integers (explore/page_data.h, packed_ints) read as the
// pages' script reads them (draw.js, dyncomicUnpack), for the explore tests.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace dyncomic::testing {

inline std::vector<long> unpacked_ints(std::string_view text, std::size_t lag) {
  static constexpr std::string_view kDigits =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::vector<long> values;
  for (std::size_t at = 0; at < text.size();) {
    unsigned long value = 0;
    int shift = 0;
    unsigned digit = 0;
    do {
      digit = static_cast<unsigned>(kDigits.find(text[at++]));
      value |= static_cast<unsigned long>(digit & 0x1F) << shift;
      shift += 5;
    } while ((digit & 0x20) != 0 && at < text.size());
    const long delta =
        (value & 1) != 0 ? -static_cast<long>((value + 1) / 2) : static_cast<long>(value / 2);
    const std::size_t i = values.size();
    values.push_back(delta + (i >= lag ? values[i - lag] : 0));
  }
  return values;
}

}  // namespace dyncomic::testing
