// Building messages from pieces without temporaries.
//
// GCC 12 warns (-Wrestrict, a false positive) on `"literal" + std::string`;
// str_cat appends into one reserved string instead.
#pragma once

#include <string>
#include <string_view>

namespace dyncomic {

template <typename... Parts>
std::string str_cat(const Parts&... parts) {
  std::string result;
  result.reserve((std::string_view(parts).size() + ... + 0));
  (result.append(std::string_view(parts)), ...);
  return result;
}

}  // namespace dyncomic
