// ASCII case folding for keywords and names in files and on the command line
// (BVH joint names, format names, axis names): locale-independent.
#pragma once

#include <cctype>
#include <string>
#include <string_view>

namespace dyncomic {

inline std::string ascii_lower(std::string_view text) {
  std::string out(text);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

}  // namespace dyncomic
