// Numbers in the commands' readable summaries.
#pragma once

#include <cstdio>
#include <string>

namespace dyncomic::cli {

// `value` printed with one printf conversion (`pattern` such as "%.3f").
inline std::string number_text(const char* pattern, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, pattern, value);
  return buffer;
}

}  // namespace dyncomic::cli
