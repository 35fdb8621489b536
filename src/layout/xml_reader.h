// Reading layouts and templates: XML with every node located (file:line:col).
//
// pugixml reports byte offsets of nodes and parse errors; XmlFile keeps the
// text so that both become `file:line:col` (common/text_location.h), and
// ElementReader reads one element's attributes strictly: an unknown
// attribute or child element, or a value that does not parse, is an
// InputError at its own position (docs/conventions.md, "Errors").
#pragma once

#include <cstddef>
#include <filesystem>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <pugixml.hpp>

#include "dyncomic/common/error.h"
#include "dyncomic/common/str_cat.h"
#include "dyncomic/layout/color.h"

namespace dyncomic {

// The longest text or attribute value a layout or template may hold: far
// more than any caption, header or font name needs (a page holds a few
// thousand characters), and small enough that shaping it stays quick; a
// 10 MB header would take seconds and a gigabyte to shape only to be cut.
inline constexpr std::size_t kMaxTextBytes = 1 << 20;

// `value` in quotes for a message: at most 60 bytes of it (then "…"), its
// controls replaced (common/utf8.h), so that the message stays one short line.
std::string quote_value(std::string_view value);

// One XML file, parsed, with its text kept for locations. Not copyable:
// nodes point into it.
class XmlFile {
 public:
  // Parses `text`; `file_name` is used in messages and to resolve relative
  // paths. Throws InputError at the parse error's line and column.
  XmlFile(std::string text, std::string file_name);
  XmlFile(const XmlFile&) = delete;
  XmlFile& operator=(const XmlFile&) = delete;

  const std::string& file_name() const { return file_name_; }
  // The folder relative paths inside the file are read from.
  std::filesystem::path directory() const;
  // The document's single root element.
  pugi::xml_node root() const { return document_.document_element(); }

  SourceLocation where(pugi::xml_node node) const;
  // Where attribute `name` of `node` is written (its name's first byte);
  // the node's location if it cannot be found.
  SourceLocation where(pugi::xml_node node, std::string_view name) const;

 private:
  std::string text_;
  std::string file_name_;
  pugi::xml_document document_;
};

// The whole file at `path`, parsed. Throws InputError naming the path when it
// cannot be read.
std::string read_text_file(const std::string& path);

// Reads the attributes and children of one element strictly.
class ElementReader {
 public:
  // Fails at the first attribute of `node` not in `attributes`.
  ElementReader(const XmlFile& file, pugi::xml_node node,
                std::initializer_list<std::string_view> attributes);

  pugi::xml_node node() const { return node_; }
  const XmlFile& file() const { return *file_; }

  // The child elements, failing at the first whose name is not in
  // `allowed`, or at non-blank text (unless `text_allowed`).
  std::vector<pugi::xml_node> children(std::initializer_list<std::string_view> allowed,
                                       bool text_allowed = false) const;
  // The element's text content, trimmed; "" when empty.
  std::string text() const;

  std::optional<std::string> string(std::string_view name) const;
  // A length such as "12mm", "0.5in", "10pt", "3cm" or "24px" (1/96 in), in
  // points, as page/length.h parses it.
  std::optional<double> length(std::string_view name, double min = 0, double max = 1e6) const;
  std::optional<double> number(std::string_view name, double min, double max) const;
  std::optional<int> integer(std::string_view name, int min, int max) const;
  std::optional<Color> color(std::string_view name) const;
  // A comma- or space-separated list of lengths ("3pt 2pt"), points.
  std::optional<std::vector<double>> lengths(std::string_view name) const;
  // One of `choices` (name → value); fails listing them otherwise.
  template <typename T>
  std::optional<T> choice(std::string_view name,
                          std::initializer_list<std::pair<std::string_view, T>> choices) const {
    const auto value = string(name);
    if (!value) return std::nullopt;
    std::string expected;
    for (const auto& [text, result] : choices) {
      if (*value == text) return result;
      expected += expected.empty() ? "" : ", ";
      expected += text;
    }
    fail(name, str_cat("'", *value, "' is no valid ", name, " (expected one of: ", expected, ")"));
  }

  // Throws InputError at attribute `name` (or at the element when `name` is empty).
  [[noreturn]] void fail(std::string_view name, const std::string& message) const;

 private:
  const XmlFile* file_;
  pugi::xml_node node_;
};

}  // namespace dyncomic
