#include "dyncomic/common/text_location.h"

#include <algorithm>

namespace dyncomic {

SourceLocation location_at(std::string_view text, std::size_t offset, std::string file) {
  offset = std::min(offset, text.size());
  int line = 1;
  std::size_t line_start = 0;
  for (std::size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n' || (text[i] == '\r' && (i + 1 >= text.size() || text[i + 1] != '\n'))) {
      ++line;
      line_start = i + 1;
    }
  }
  return {std::move(file), line, static_cast<int>(offset - line_start) + 1};
}

}  // namespace dyncomic
