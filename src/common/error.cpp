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

InputError::InputError(SourceLocation where, std::string message, std::string remedy_field)
    : std::runtime_error(where.to_string() + ": " + message),
      where_(std::move(where)),
      message_(std::move(message)),
      remedy_field_(std::move(remedy_field)) {}

RequestError::RequestError(std::string field, std::string message)
    : RequestError(std::move(field), "", std::move(message)) {}

RequestError::RequestError(std::string field, std::string value, std::string message)
    : std::runtime_error(field + (value.empty() ? "" : " " + value) + ": " + message),
      field_(std::move(field)),
      value_(std::move(value)),
      message_(std::move(message)) {}

void TextOrigin::fail(const std::string& message) const {
  if (kind == Kind::kField) throw RequestError(name, message);
  throw InputError({name, 0, 0}, message);
}

}  // namespace dyncomic
