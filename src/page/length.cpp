#include "dyncomic/page/length.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <sstream>
#include <string>
#include <tuple>

#include <fast_float/fast_float.h>

#include "dyncomic/common/error.h"

namespace dyncomic {
namespace {

struct Unit {
  std::string_view suffix;
  double points;
};
constexpr std::array kUnits = {Unit{"mm", kPointsPerMillimetre},
                               Unit{"cm", 10 * kPointsPerMillimetre}, Unit{"in", kPointsPerInch},
                               Unit{"pt", 1.0}, Unit{"px", kPointsPerPixel}};

struct NamedSize {
  std::string_view name;
  double width, height;  // points, portrait
};
constexpr std::array kPageSizes = {
    NamedSize{"A3", 297 * kPointsPerMillimetre, 420 * kPointsPerMillimetre},
    NamedSize{"A4", 210 * kPointsPerMillimetre, 297 * kPointsPerMillimetre},
    NamedSize{"A5", 148 * kPointsPerMillimetre, 210 * kPointsPerMillimetre},
    NamedSize{"A6", 105 * kPointsPerMillimetre, 148 * kPointsPerMillimetre},
    NamedSize{"B4", 250 * kPointsPerMillimetre, 353 * kPointsPerMillimetre},
    NamedSize{"B5", 176 * kPointsPerMillimetre, 250 * kPointsPerMillimetre},
    NamedSize{"Letter", 8.5 * kPointsPerInch, 11 * kPointsPerInch},
    NamedSize{"Legal", 8.5 * kPointsPerInch, 14 * kPointsPerInch},
    NamedSize{"Tabloid", 11 * kPointsPerInch, 17 * kPointsPerInch},
    NamedSize{"Comic", 6.625 * kPointsPerInch, 10.25 * kPointsPerInch},
};
constexpr std::string_view kLandscapeSuffix = "-landscape";

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

std::string_view trim(std::string_view text) {
  while (!text.empty() && is_blank(text.front())) text.remove_prefix(1);
  while (!text.empty() && is_blank(text.back())) text.remove_suffix(1);
  return text;
}

char lower(char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); }

bool equal_ignoring_case(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(),
                                            [](char x, char y) { return lower(x) == lower(y); });
}

bool ends_with_ignoring_case(std::string_view text, std::string_view suffix) {
  return text.size() >= suffix.size() &&
         equal_ignoring_case(text.substr(text.size() - suffix.size()), suffix);
}

std::string unit_list() {
  std::string list;
  for (const Unit& unit : kUnits) list += (list.empty() ? "" : ", ") + std::string(unit.suffix);
  return list;
}

std::string size_names() {
  std::string names;
  for (const NamedSize& size : kPageSizes)
    names += (names.empty() ? "" : ", ") + std::string(size.name);
  return names;
}

}  // namespace

std::optional<double> parse_length(std::string_view text) {
  text = trim(text);
  for (const Unit& unit : kUnits) {
    if (text.size() <= unit.suffix.size() || !ends_with_ignoring_case(text, unit.suffix)) continue;
    std::string_view number = trim(text.substr(0, text.size() - unit.suffix.size()));
    if (!number.empty() && number.front() == '+') number.remove_prefix(1);
    double value = 0;
    const auto [end, error] =
        fast_float::from_chars(number.data(), number.data() + number.size(), value);
    if (number.empty() || error != std::errc() || end != number.data() + number.size() ||
        !std::isfinite(value) || value < 0)
      return std::nullopt;
    // A finite number of a large unit may still overflow in points
    // ("1e308mm"): no length either.
    const double points = value * unit.points;
    if (!std::isfinite(points)) return std::nullopt;
    return points;
  }
  return std::nullopt;
}

std::string length_problem(std::string_view text) {
  return "'" + std::string(text) + "' is no length (expected a number with a unit: " + unit_list() +
         ", such as 210mm or 8.5in)";
}

std::string points_text(double points) {
  std::ostringstream out;
  out << points << " pt";
  return out.str();
}

std::optional<PageSize> named_page_size(std::string_view name) {
  name = trim(name);
  bool landscape = false;
  if (name.size() > kLandscapeSuffix.size() && ends_with_ignoring_case(name, kLandscapeSuffix)) {
    landscape = true;
    name.remove_suffix(kLandscapeSuffix.size());
  }
  for (const NamedSize& size : kPageSizes) {
    if (!equal_ignoring_case(size.name, name)) continue;
    if (landscape) return PageSize{size.height, size.width};
    return PageSize{size.width, size.height};
  }
  return std::nullopt;
}

PageSize parse_page_size(std::string_view text) {
  constexpr const char* kField = "page_size";
  if (const auto named = named_page_size(text)) return *named;
  const std::string quoted = "'" + std::string(text) + "'";
  const std::size_t cross = text.find_first_of("xX");
  if (cross == std::string_view::npos) {
    throw RequestError(kField, quoted +
                                   " is no page size (expected WIDTHxHEIGHT with units, such as "
                                   "210mmx297mm, or a name: " +
                                   size_names() + ", optionally -landscape)");
  }
  const std::string_view width_text = text.substr(0, cross), height_text = text.substr(cross + 1);
  const auto width = parse_length(width_text), height = parse_length(height_text);
  for (const auto& [side, value, side_text] :
       {std::tuple{"width", width, width_text}, std::tuple{"height", height, height_text}}) {
    if (!value) {
      throw RequestError(
          kField, quoted + ": the " + std::string(side) + " '" + std::string(trim(side_text)) +
                      "' is no length (expected a number with a unit: " + unit_list() +
                      ", such as 210mmx297mm)");
    }
    if (*value <= 0)
      throw RequestError(kField, quoted + ": the " + std::string(side) + " must be more than 0");
  }
  return PageSize{*width, *height};
}

}  // namespace dyncomic
