#include "dyncomic/common/error.h"

namespace dyncomic {

std::string SourceLocation::to_string() const {
  std::string text = file;
  if (line > 0) {
    text += ':' + std::to_string(line);
    if (column > 0) text += ':' + std::to_string(column);
  }
  return text;
}

InputError::InputError(SourceLocation where, std::string message)
    : std::runtime_error(where.to_string() + ": " + message),
      where_(std::move(where)),
      message_(std::move(message)) {}

}  // namespace dyncomic
