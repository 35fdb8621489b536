// Building messages from pieces: one reserved string, no temporaries (GCC 12
// has no std::format).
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
