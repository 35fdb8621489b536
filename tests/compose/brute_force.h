// The slow, obviously correct reference for row wrapping.
#pragma once

#include <algorithm>
#include <limits>
#include <vector>

#include "dyncomic/compose/row_wrapping.h"

namespace dyncomic::testing {

// The least §6.3 cost over every way of cutting the panels into `rows`
// non-empty consecutive rows (all C(n−1, rows−1) of them).
inline double brute_force_cost(const std::vector<double>& widths, double gutter, double row_width,
                               int rows) {
  const int n = static_cast<int>(widths.size());
  double best = std::numeric_limits<double>::infinity();
  std::vector<int> starts(rows, 0);
  const auto recurse = [&](auto& self, int row, int from) -> void {
    if (row == rows) {
      best = std::min(best, row_breaks_cost(widths, gutter, row_width, starts));
      return;
    }
    for (int start = from; start <= n - (rows - row); ++start) {
      starts[row] = start;
      self(self, row + 1, start + 1);
    }
  };
  recurse(recurse, 1, 1);
  return best;
}

}  // namespace dyncomic::testing
