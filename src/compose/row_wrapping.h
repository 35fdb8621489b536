// Optimal row wrapping of a comic's panels (§6.3), as optimal line breaking does.
//
// §6.3 chooses the wrapping points "minimizing [the sum of] the squared
// marginal or excess lengths at every row". Every row counts, the last one
// included: unlike a paragraph, a comic page's last row is meant to be full.
// The row cost (row_width − natural row length)² is a convex function of the
// row's length, so the costs of the rows (i, j] satisfy the quadrangle
// inequality (they are Monge); the best split point of a row ending at j then
// never moves left as j grows, and each row count's layer of the dynamic
// programme is filled by divide and conquer in O(n log n): O(R·n log n) for R
// rows instead of O(R·n²), and no search over the C(n−1, R−1) splits. With
// the row count free, one programme of O(n log n) does (wrap_rows_any_count).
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

// Like wrap_rows, with the number of rows free in [1, max_rows]: the
// wrapping of least cost over every row count. Without the limit the layers
// of wrap_rows collapse into one programme, solved in O(n log n). The least
// cost of k rows is convex in k (Monge costs; Aggarwal, Schieber & Tokuyama
// 1994), so when the best wrapping has more than max_rows rows the best
// within the limit has exactly max_rows. Requires 1 <= max_rows <= natural_widths.size().
RowBreaks wrap_rows_any_count(std::span<const double> natural_widths, double gutter,
                              double row_width, int max_rows);

// RowBreaks::cost of the given breaks (row_starts as in RowBreaks).
double row_breaks_cost(std::span<const double> natural_widths, double gutter, double row_width,
                       std::span<const int> row_starts);

// Justification (§6.3, "fill the row"): every panel of a row is widened by one
// common factor so the row spans its width, but by at most this factor; a row
// that would need more keeps the rest as white space at its end (a ragged row,
// as a paragraph's short last line). 1.25 lets a panel be a quarter wider than
// its picture (the picture is centred in it); beyond that panels look empty.
inline constexpr double kMaxRowStretch = 1.25;

// The panel widths of one justified row: `natural_widths` × s with
// s = (row_width − gutters) / Σ natural_widths, capped at kMaxRowStretch. A row
// longer than its width (s < 1) is always shrunk to fit exactly: a row never
// crosses the page margin; the quadratic objective keeps such rows rare and
// short of the width by little. Points.
std::vector<double> justify_row(std::span<const double> natural_widths, double gutter,
                                double row_width);

}  // namespace dyncomic
