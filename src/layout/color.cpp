#include "dyncomic/layout/color.h"

#include <array>

namespace dyncomic {
namespace {

std::optional<int> hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return std::nullopt;
}

}  // namespace

std::optional<Color> parse_color(std::string_view text) {
  if (text == "black") return Color{0, 0, 0, 1};
  if (text == "white") return Color{1, 1, 1, 1};
  if (text == "transparent") return Color{0, 0, 0, 0};
  if (text.size() < 2 || text[0] != '#') return std::nullopt;
  const std::string_view digits = text.substr(1);
  std::array<int, 8> values{};
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i >= values.size()) return std::nullopt;
    const auto d = hex_digit(digits[i]);
    if (!d) return std::nullopt;
    values[i] = *d;
  }
  const auto channel = [&](std::size_t i) {
    return (values[2 * i] * 16 + values[2 * i + 1]) / 255.0;
  };
  switch (digits.size()) {
    case 3:
      return Color{values[0] / 15.0, values[1] / 15.0, values[2] / 15.0, 1};
    case 6:
      return Color{channel(0), channel(1), channel(2), 1};
    case 8:
      return Color{channel(0), channel(1), channel(2), channel(3)};
    default:
      return std::nullopt;
  }
}

Color mix(const Color& c, const Color& towards, double t) {
  const auto lerp = [t](double a, double b) { return a + (b - a) * t; };
  return {lerp(c.r, towards.r), lerp(c.g, towards.g), lerp(c.b, towards.b), lerp(c.a, towards.a)};
}

double luminance(const Color& c) { return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b; }

}  // namespace dyncomic
