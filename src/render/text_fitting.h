// Fitting a caption into its box: shrink, then wrap, never spill (docs/publishing.md).
//
// A pure function over measured text, as minikin's line breaker is: the
// caller says how wide a string is at 1 pt, the fitter says at which size
// and on which lines it goes.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace dyncomic {

struct TextBox {
  double width = 0, height = 0;  // points
  double max_size = 8;           // the template's size, points
  double min_size = 4;           // no smaller: below this print is unreadable
  double line_spacing = 1.15;    // line height / font size
};

struct FittedText {
  double size = 0;  // points, in [min_size, max_size]
  std::vector<std::string> lines;
  bool truncated = false;  // even at min_size it did not fit: the last line ends in "…"
};

// The advance width of a string at 1 pt.
using MeasureText = std::function<double(std::string_view)>;

// Lays `text` into `box`: the largest size (in steps of 1/4 pt from
// max_size down to min_size) at which its lines — broken at "\n", at
// spaces, between CJK characters, and inside words only when one word
// alone is too wide — fit both the width and the height. Where nothing
// fits at min_size, keeps the lines that do and ends the last with "…".
// Every line's width at `size` is at most box.width, and
// lines.size() × size × line_spacing is at most box.height (at least one
// line is kept, shrunk further if the box is lower than one line).
FittedText fit_text(std::string_view text, const TextBox& box, const MeasureText& measure);

}  // namespace dyncomic
