// Colours of a template (templates/*.xml).
#pragma once

#include <optional>
#include <string_view>

namespace dyncomic {

// An sRGB colour with straight (not premultiplied) alpha; every channel in [0, 1].
struct Color {
  double r = 0, g = 0, b = 0, a = 1;

  friend bool operator==(const Color&, const Color&) = default;
};

// "#rgb", "#rrggbb", "#rrggbbaa" (hex digits, either case) or one of the
// names black, white, transparent. nullopt for anything else.
std::optional<Color> parse_color(std::string_view text);

// `c` mixed with `towards`: t = 0 gives `c`, t = 1 gives `towards` (alpha mixed too).
Color mix(const Color& c, const Color& towards, double t);

// Luminance in [0, 1] (Rec. 709 weights on the sRGB values), to judge contrast.
double luminance(const Color& c);

}  // namespace dyncomic
