#include "dyncomic/motion/json_input.h"

#include <algorithm>
#include <utility>

#include "dyncomic/common/error.h"
#include "dyncomic/common/utf8.h"

namespace dyncomic {

namespace {

// The 1-based line and column of byte `offset` of `text`.
std::pair<int, int> line_and_column(std::string_view text, std::size_t offset) {
  offset = std::min(offset, text.size());
  int line = 1, column = 1;
  for (std::size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return {line, column};
}

}  // namespace

nlohmann::json parse_json(std::string_view text, const std::string& file) {
  try {
    return nlohmann::json::parse(text.begin(), text.end());
  } catch (const nlohmann::json::out_of_range& error) {
    // A number too large for a double ("1e3084"): nlohmann names the text
    // of the number but not where it stands, so the first place it does is
    // the location (found by fuzzing: it escaped as no InputError).
    std::string message = error.what();
    std::size_t offset = text.size();
    if (const auto open = message.find('\''), close = message.rfind('\'');
        open != std::string::npos && close > open) {
      offset = text.find(std::string_view(message).substr(open + 1, close - open - 1));
      message = "number out of range: " + message.substr(open + 1, close - open - 1);
    }
    const auto [line, column] = line_and_column(text, offset);
    throw InputError({file, line, column}, "not valid JSON: " + message);
  } catch (const nlohmann::json::parse_error& error) {
    // nlohmann counts bytes from 1; turn the offset into a line and column.
    const auto [line, column] = line_and_column(text, error.byte > 0 ? error.byte - 1 : 0);
    // "[json.exception.parse_error.101] parse error at line 1, column 2:
    // syntax error while parsing value - ..." → the part after the last ": ".
    std::string message = error.what();
    if (const auto at = message.find("syntax error"); at != std::string::npos)
      message = message.substr(at);
    else if (const auto colon = message.rfind(": "); colon != std::string::npos)
      message = message.substr(colon + 2);
    for (char& c : message)
      if (static_cast<unsigned char>(c) < 0x20) c = ' ';
    // nlohmann quotes what it last read: bytes that may not be UTF-8.
    throw InputError({file, line, column}, "not valid JSON: " + printable_utf8(message));
  }
}

}  // namespace dyncomic
