#include "dyncomic/layout/xml_reader.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "dyncomic/common/str_cat.h"
#include "dyncomic/common/text_location.h"
#include "dyncomic/common/utf8.h"
#include "dyncomic/page/length.h"

namespace dyncomic {
namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

std::string_view trim(std::string_view text) {
  while (!text.empty() && is_space(text.front())) text.remove_prefix(1);
  while (!text.empty() && is_space(text.back())) text.remove_suffix(1);
  return text;
}

std::optional<double> parse_number(std::string_view text) {
  text = trim(text);
  if (text.empty()) return std::nullopt;
  if (text.front() == '+') text.remove_prefix(1);
  double value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || !std::isfinite(value))
    return std::nullopt;
  return value;
}

std::string format_number(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

}  // namespace

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({path, 0, 0}, std::string("cannot open: ") + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError({path, 0, 0}, "cannot read");
  return text.str();
}

std::string quote_value(std::string_view value) {
  // Enough to recognise the value; a 10 MB attribute makes a one-line message still.
  constexpr std::size_t kMaxQuotedBytes = 60;
  std::size_t keep = std::min(value.size(), kMaxQuotedBytes);
  // Never cut inside a UTF-8 sequence.
  while (keep < value.size() && keep > 0 &&
         (static_cast<unsigned char>(value[keep]) & 0xC0) == 0x80)
    --keep;
  std::string shown = printable_utf8(value.substr(0, keep));
  if (keep < value.size()) shown += "…";
  return "'" + shown + "'";
}

XmlFile::XmlFile(std::string text, std::string file_name)
    : text_(std::move(text)), file_name_(std::move(file_name)) {
  // pugixml reads the bytes as they are; text that is not UTF-8 would reach
  // the pages and the PDF's metadata, so it is refused where it starts.
  if (const std::size_t bad = invalid_utf8_offset(text_); bad != std::string::npos) {
    throw InputError(location_at(text_, bad, file_name_),
                     "invalid UTF-8 (the file must be UTF-8 text)");
  }
  const pugi::xml_parse_result result =
      document_.load_buffer(text_.data(), text_.size(), pugi::parse_default, pugi::encoding_utf8);
  if (!result) {
    throw InputError(location_at(text_, static_cast<std::size_t>(result.offset), file_name_),
                     std::string("malformed XML: ") + result.description());
  }
  if (!root()) throw InputError({file_name_, 0, 0}, "no root element");
}

std::filesystem::path XmlFile::directory() const {
  return std::filesystem::path(file_name_).parent_path();
}

SourceLocation XmlFile::where(pugi::xml_node node) const {
  const std::ptrdiff_t offset = node.offset_debug();
  if (offset < 0) return {file_name_, 0, 0};
  // pugixml points at the element's name; the user wrote '<' just before it.
  const auto at = static_cast<std::size_t>(offset);
  return location_at(text_, at > 0 && text_[at - 1] == '<' ? at - 1 : at, file_name_);
}

SourceLocation XmlFile::where(pugi::xml_node node, std::string_view name) const {
  const std::ptrdiff_t offset = node.offset_debug();
  if (offset < 0 || name.empty()) return where(node);
  // The attribute is inside the start tag: find ` name =` after the element name.
  std::size_t from = static_cast<std::size_t>(offset);
  while (true) {
    const std::size_t found = text_.find(name, from);
    if (found == std::string::npos) return where(node);
    std::size_t after = found + name.size();
    while (after < text_.size() && is_space(text_[after])) ++after;
    if (found > 0 && is_space(text_[found - 1]) && after < text_.size() && text_[after] == '=')
      return location_at(text_, found, file_name_);
    from = found + 1;
  }
}

ElementReader::ElementReader(const XmlFile& file, pugi::xml_node node,
                             std::initializer_list<std::string_view> attributes)
    : file_(&file), node_(node) {
  for (const pugi::xml_attribute attribute : node.attributes()) {
    const std::string_view name = attribute.name();
    if (std::find(attributes.begin(), attributes.end(), name) != attributes.end()) continue;
    std::string expected;
    for (const std::string_view allowed : attributes) {
      expected += expected.empty() ? "" : ", ";
      expected += allowed;
    }
    fail(name, str_cat("unknown attribute '", name, "' on <", node.name(), ">",
                       expected.empty() ? std::string(" (it takes none)")
                                        : str_cat(" (expected one of: ", expected, ")")));
  }
}

std::vector<pugi::xml_node> ElementReader::children(std::initializer_list<std::string_view> allowed,
                                                    bool text_allowed) const {
  std::vector<pugi::xml_node> result;
  for (const pugi::xml_node child : node_.children()) {
    switch (child.type()) {
      case pugi::node_element: {
        const std::string_view name = child.name();
        if (std::find(allowed.begin(), allowed.end(), name) == allowed.end()) {
          std::string expected;
          for (const std::string_view a : allowed) {
            expected += expected.empty() ? "" : ", ";
            expected += str_cat("<", a, ">");
          }
          throw InputError(file_->where(child),
                           str_cat("unknown element <", name, "> in <", node_.name(), ">",
                                   expected.empty() ? std::string(" (it takes no elements)")
                                                    : str_cat(" (expected ", expected, ")")));
        }
        result.push_back(child);
        break;
      }
      case pugi::node_pcdata:
      case pugi::node_cdata:
        if (!text_allowed && !trim(child.value()).empty()) {
          throw InputError(
              file_->where(child.type() == pugi::node_pcdata ? node_ : child),
              str_cat("unexpected text '", trim(child.value()), "' in <", node_.name(), ">"));
        }
        break;
      default:  // comments, processing instructions
        break;
    }
  }
  return result;
}

std::string ElementReader::text() const {
  std::string text;
  for (const pugi::xml_node child : node_.children()) {
    if (child.type() == pugi::node_pcdata || child.type() == pugi::node_cdata)
      text += child.value();
  }
  if (text.size() > kMaxTextBytes) {
    throw InputError(file_->where(node_),
                     str_cat("text of ", std::to_string(text.size()), " bytes in <", node_.name(),
                             ">: at most ", std::to_string(kMaxTextBytes)));
  }
  return std::string(trim(text));
}

std::optional<std::string> ElementReader::string(std::string_view name) const {
  const pugi::xml_attribute attribute = node_.attribute(std::string(name).c_str());
  if (!attribute) return std::nullopt;
  const std::size_t size = std::strlen(attribute.value());
  if (size > kMaxTextBytes)
    fail(name, str_cat("a value of ", std::to_string(size), " bytes: at most ",
                       std::to_string(kMaxTextBytes)));
  return std::string(attribute.value());
}

std::optional<double> ElementReader::length(std::string_view name, double min, double max) const {
  const auto value = string(name);
  if (!value) return std::nullopt;
  const auto points = parse_length(*value);
  if (!points) {
    fail(name,
         quote_value(*value) + " is no length (expected a number with a unit: mm, cm, in, pt, px)");
  }
  if (*points < min || *points > max) {
    fail(name, "length " + quote_value(*value) + " is out of range (expected " +
                   format_number(min) + " pt to " + format_number(max) + " pt)");
  }
  return points;
}

std::optional<double> ElementReader::number(std::string_view name, double min, double max) const {
  const auto value = string(name);
  if (!value) return std::nullopt;
  const auto number = parse_number(*value);
  if (!number) fail(name, quote_value(*value) + " is no number");
  if (*number < min || *number > max) {
    fail(name, quote_value(*value) + " is out of range (expected " + format_number(min) + " to " +
                   format_number(max) + ")");
  }
  return number;
}

std::optional<int> ElementReader::integer(std::string_view name, int min, int max) const {
  const auto value = string(name);
  if (!value) return std::nullopt;
  const std::string_view digits = trim(*value);
  int number = 0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), number);
  if (digits.empty() || error != std::errc() || end != digits.data() + digits.size())
    fail(name, quote_value(*value) + " is no whole number");
  if (number < min || number > max) {
    fail(name, quote_value(*value) + " is out of range (expected " + std::to_string(min) + " to " +
                   std::to_string(max) + ")");
  }
  return number;
}

std::optional<Color> ElementReader::color(std::string_view name) const {
  const auto value = string(name);
  if (!value) return std::nullopt;
  const auto color = parse_color(trim(*value));
  if (!color) {
    fail(name, quote_value(*value) +
                   " is no colour (expected #rgb, #rrggbb, #rrggbbaa, black, white or "
                   "transparent)");
  }
  return color;
}

std::optional<std::vector<double>> ElementReader::lengths(std::string_view name) const {
  const auto value = string(name);
  if (!value) return std::nullopt;
  std::vector<double> result;
  std::string_view rest = *value;
  while (true) {
    while (!rest.empty() && (is_space(rest.front()) || rest.front() == ',')) rest.remove_prefix(1);
    if (rest.empty()) break;
    std::size_t end = 0;
    while (end < rest.size() && !is_space(rest[end]) && rest[end] != ',') ++end;
    const auto points = parse_length(rest.substr(0, end));
    if (!points || *points < 0) {
      fail(name,
           str_cat("'", rest.substr(0, end),
                   "' is no length (expected a list of lengths with units, such as '3pt 2pt')"));
    }
    result.push_back(*points);
    rest.remove_prefix(end);
  }
  return result;
}

void ElementReader::fail(std::string_view name, const std::string& message) const {
  throw InputError(name.empty() ? file_->where(node_) : file_->where(node_, name), message);
}

}  // namespace dyncomic
