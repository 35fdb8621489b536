#include "dyncomic/motion/json_input.h"

#include "dyncomic/common/error.h"

namespace dyncomic {

nlohmann::json parse_json(std::string_view text, const std::string& file) {
  try {
    return nlohmann::json::parse(text.begin(), text.end());
  } catch (const nlohmann::json::parse_error& error) {
    // nlohmann counts bytes from 1; turn the offset into a line and column.
    const std::size_t offset = std::min(error.byte > 0 ? error.byte - 1 : 0, text.size());
    int line = 1, column = 1;
    for (std::size_t i = 0; i < offset; ++i) {
      if (text[i] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    // "[json.exception.parse_error.101] parse error at line 1, column 2:
    // syntax error while parsing value - ..." → the part after the last ": ".
    std::string message = error.what();
    if (const auto at = message.find("syntax error"); at != std::string::npos)
      message = message.substr(at);
    else if (const auto colon = message.rfind(": "); colon != std::string::npos)
      message = message.substr(colon + 2);
    for (char& c : message)
      if (static_cast<unsigned char>(c) < 0x20) c = ' ';
    throw InputError({file, line, column}, "not valid JSON: " + message);
  }
}

}  // namespace dyncomic
