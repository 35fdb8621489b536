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
  // Infinite when no wrapping keeps every row within the min_row_scale
  // limit; row_starts are then those of the best wrapping without the limit.
  double cost = 0;
};

// Breaks panels of `natural_widths` (points) into exactly `rows` consecutive
// non-empty rows minimising RowBreaks::cost, by dynamic programming.
// With min_row_scale > 0, rows whose panels would have to shrink below that
// factor to fit row_width (Σ widths × min_row_scale + gutters > row_width) are
// not considered. Requires 1 <= rows <= natural_widths.size().
RowBreaks wrap_rows(std::span<const double> natural_widths, double gutter, double row_width,
                    int rows, double min_row_scale = 0);

// Like wrap_rows, with the number of rows free in [1, max_rows]: the
// wrapping of least cost over every row count. Without the limit the layers
// of wrap_rows collapse into one programme, solved in O(n log n). The least
// cost of k rows is convex in k (Monge costs; Aggarwal, Schieber & Tokuyama
// 1994), so when the best wrapping has more than max_rows rows the best
// within the limit has exactly max_rows. Requires 1 <= max_rows <= natural_widths.size().
RowBreaks wrap_rows_any_count(std::span<const double> natural_widths, double gutter,
                              double row_width, int max_rows, double min_row_scale = 0);

// RowBreaks::cost of the given breaks (row_starts as in RowBreaks).
double row_breaks_cost(std::span<const double> natural_widths, double gutter, double row_width,
                       std::span<const int> row_starts);

// Justification (§6.3, "fill the row"): every panel of a row is scaled by one
// common factor s so the row spans its width. The bound on s:
// - stretching: at most kMaxRowStretch; a row that would need more keeps the
//   rest as white space at its end (a ragged row, as a paragraph's short last
//   line). 1.25 lets a panel be a quarter wider than its picture (the picture
//   is centred in it); beyond that panels look empty.
// - shrinking: where the row count is free (pages of --panels and
//   --threshold comics), rows are planned with min_row_scale = kMinRowScale,
//   so s >= 0.8, the same bound the other way (1 / 1.25): the
//   picture is drawn a fifth smaller than its natural size, and the narrowest
//   panel (kMinPanelAspect) still holds its caption. Where the rows are given
//   (a --fit page's R rows, §6.3) the objective alone keeps rows near the
//   width; a row longer than its width is always shrunk to fit exactly, so a
//   row never crosses the page margin.
inline constexpr double kMaxRowStretch = 1.25;
inline constexpr double kMinRowScale = 0.8;

// The panel widths of one justified row: `natural_widths` × s with
// s = (row_width − gutters) / Σ natural_widths, at most kMaxRowStretch. Points.
std::vector<double> justify_row(std::span<const double> natural_widths, double gutter,
                                double row_width);

}  // namespace dyncomic
