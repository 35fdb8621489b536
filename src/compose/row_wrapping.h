// Optimal row wrapping of a comic's panels (§6.3), as optimal line breaking does.
#pragma once

#include <span>
#include <vector>

namespace dyncomic {

struct RowBreaks {
  // Index of the first panel of each row; row_starts[0] == 0, strictly increasing.
  std::vector<int> row_starts;
  // Σ over all rows (the last included) of (row_width − natural row length)²,
  // natural row length = Σ panel widths + gutters between them; points².
  double cost = 0;
};

// Breaks panels of `natural_widths` (points) into exactly `rows` consecutive
// non-empty rows minimising RowBreaks::cost, by dynamic programming.
// Requires 1 <= rows <= natural_widths.size().
RowBreaks wrap_rows(std::span<const double> natural_widths, double gutter, double row_width,
                    int rows);

}  // namespace dyncomic
