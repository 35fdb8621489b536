#include "dyncomic/compose/row_wrapping.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>

#include <gtest/gtest.h>

#include "brute_force.h"

namespace dyncomic {
namespace {

using testing::brute_force_cost;

// The textbook O(rows · n²) programme, as a reference for instances too big to enumerate.
double quadratic_programme_cost(const std::vector<double>& widths, double gutter, double row_width,
                                int rows) {
  const int n = static_cast<int>(widths.size());
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> previous(n + 1, inf), current(n + 1, inf);
  previous[0] = 0;
  for (int r = 1; r <= rows; ++r) {
    std::fill(current.begin(), current.end(), inf);
    for (int j = r; j <= n; ++j) {
      double length = -gutter;
      for (int i = j - 1; i >= r - 1; --i) {
        length += widths[i] + gutter;
        current[j] =
            std::min(current[j], previous[i] + (row_width - length) * (row_width - length));
      }
    }
    std::swap(previous, current);
  }
  return previous[n];
}

void expect_valid_breaks(const RowBreaks& breaks, int panels, int rows) {
  ASSERT_EQ(static_cast<int>(breaks.row_starts.size()), rows);
  EXPECT_EQ(breaks.row_starts[0], 0);
  for (int r = 1; r < rows; ++r) EXPECT_LT(breaks.row_starts[r - 1], breaks.row_starts[r]);
  EXPECT_LT(breaks.row_starts.back(), panels);
}

TEST(RowWrapping, HandCases) {
  const struct {
    const char* name;
    std::vector<double> widths;
    double gutter, row_width;
    int rows;
    std::vector<int> starts;
    double cost;
  } cases[] = {
      {"one row holds everything", {100, 50, 30}, 10, 200, 1, {0}, 0},
      {"two exact rows", {90, 100, 120, 70}, 10, 200, 2, {0, 2}, 0},
      {"one panel a row", {80, 90, 70}, 10, 100, 3, {0, 1, 2}, 400 + 100 + 900},
      // 40 | 40 40 costs 60² + 10² = 3700; 40 40 | 40 costs 10² + 60² too: the earlier break wins.
      {"ties break early", {40, 40, 40}, 10, 100, 2, {0, 1}, 3700},
      // 150 | 30 30 (cost 50² + 30²= 3400) beats 150 30 | 30 (90² + 70² = 13000).
      {"overfull rows are excess", {150, 30, 30}, 10, 100, 2, {0, 1}, 2500 + 900},
      {"the last row counts", {100, 100, 20}, 0, 100, 2, {0, 1}, 0 + 400},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const RowBreaks breaks = wrap_rows(c.widths, c.gutter, c.row_width, c.rows);
    EXPECT_EQ(breaks.row_starts, c.starts);
    EXPECT_DOUBLE_EQ(breaks.cost, c.cost);
  }
}

// Where no wrapping keeps every row within the shrink limit (four panels
// of 200 pt, rows of 238 pt: two panels never shrink into a row, so three
// rows cannot hold four panels), the cost says so and the breaks are still
// breaks: from panel 0, increasing, those of the best wrapping without
// the limit.
TEST(RowWrapping, InfeasibleRowsGiveAnInfiniteCostAndValidBreaks) {
  const std::vector<double> widths{200, 200, 200, 200};
  const RowBreaks limited = wrap_rows(widths, 8, 238, 3, 0.8);
  EXPECT_EQ(limited.cost, std::numeric_limits<double>::infinity());
  EXPECT_EQ(limited.row_starts, wrap_rows(widths, 8, 238, 3).row_starts);
  ASSERT_EQ(limited.row_starts.size(), 3u);
  EXPECT_EQ(limited.row_starts.front(), 0);
  EXPECT_TRUE(std::is_sorted(limited.row_starts.begin(), limited.row_starts.end()));
  // Four rows hold them, one each.
  EXPECT_LT(wrap_rows(widths, 8, 238, 4, 0.8).cost, std::numeric_limits<double>::infinity());
  // The free row count takes the four rows; with at most three none works.
  const RowBreaks free = wrap_rows_any_count(widths, 8, 238, 3, 0.8);
  EXPECT_EQ(free.cost, std::numeric_limits<double>::infinity());
  EXPECT_EQ(free.row_starts.front(), 0);
  EXPECT_EQ(wrap_rows_any_count(widths, 8, 238, 4, 0.8).row_starts, (std::vector<int>{0, 1, 2, 3}));
}

TEST(RowWrapping, EqualsBruteForceOnThousandRandomInstances) {
  std::mt19937 rng(63);
  std::uniform_int_distribution<int> panel_count(1, 14);
  std::uniform_real_distribution<double> width(20, 400);
  std::uniform_real_distribution<double> row_width(200, 800);
  std::uniform_real_distribution<double> gutter(0, 20);
  int instances = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    const int n = panel_count(rng);
    std::vector<double> widths(n);
    for (double& w : widths) w = width(rng);
    const double g = gutter(rng), w = row_width(rng);
    // Every row count of the instance, 1 to 5 (as far as there are panels).
    for (int rows = 1; rows <= std::min(5, n); ++rows) {
      SCOPED_TRACE("trial " + std::to_string(trial) + ": " + std::to_string(n) + " panels, " +
                   std::to_string(rows) + " rows");
      const RowBreaks breaks = wrap_rows(widths, g, w, rows);
      expect_valid_breaks(breaks, n, rows);
      const double optimum = brute_force_cost(widths, g, w, rows);
      EXPECT_NEAR(breaks.cost, optimum, 1e-9 * std::max(1.0, optimum));
      // The reported cost is the cost of the reported breaks.
      EXPECT_NEAR(row_breaks_cost(widths, g, w, breaks.row_starts), breaks.cost,
                  1e-9 * std::max(1.0, optimum));
      ++instances;
    }
    if (::testing::Test::HasFailure()) return;
  }
  EXPECT_GT(instances, 3000);  // 1,000 comics, each in every row count from 1 to 5
}

TEST(RowWrapping, FreeRowCountIsTheBestOfAllCounts) {
  std::mt19937 rng(64);
  std::uniform_real_distribution<double> width(20, 400);
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 1 + trial % 12;
    std::vector<double> widths(n);
    for (double& w : widths) w = width(rng);
    // Every other trial limits the rows, often below the free optimum's count.
    const int max_rows = trial % 2 ? n : std::uniform_int_distribution<int>(1, n)(rng);
    SCOPED_TRACE("trial " + std::to_string(trial) + ", at most " + std::to_string(max_rows) +
                 " rows");
    double best = brute_force_cost(widths, 8, 500, 1);
    int best_rows = 1;
    for (int rows = 2; rows <= max_rows; ++rows) {
      const double cost = brute_force_cost(widths, 8, 500, rows);
      if (cost < best - 1e-9 * best) {
        best = cost;
        best_rows = rows;
      }
    }
    const RowBreaks breaks = wrap_rows_any_count(widths, 8, 500, max_rows);
    EXPECT_NEAR(breaks.cost, best, 1e-9 * std::max(1.0, best));
    EXPECT_EQ(static_cast<int>(breaks.row_starts.size()), best_rows);
    expect_valid_breaks(breaks, n, best_rows);
    EXPECT_NEAR(row_breaks_cost(widths, 8, 500, breaks.row_starts), breaks.cost,
                1e-9 * std::max(1.0, best));
  }
}

// The textbook O(n²) programme with the row count free.
double quadratic_free_count_cost(const std::vector<double>& widths, double gutter,
                                 double row_width) {
  const int n = static_cast<int>(widths.size());
  std::vector<double> best(n + 1, std::numeric_limits<double>::infinity());
  best[0] = 0;
  for (int j = 1; j <= n; ++j) {
    double length = -gutter;
    for (int i = j - 1; i >= 0; --i) {
      length += widths[i] + gutter;
      best[j] = std::min(best[j], best[i] + (row_width - length) * (row_width - length));
    }
  }
  return best[n];
}

TEST(RowWrapping, FreeRowCountEqualsTheQuadraticProgrammeOnLongComics) {
  std::mt19937 rng(75);
  std::uniform_real_distribution<double> width(40, 523);
  for (int trial = 0; trial < 20; ++trial) {
    const int n = 100 + 150 * trial;
    std::vector<double> widths(n);
    for (double& w : widths) w = width(rng);
    SCOPED_TRACE(std::to_string(n) + " panels");
    const double expected = quadratic_free_count_cost(widths, 8, 523);
    const RowBreaks breaks = wrap_rows_any_count(widths, 8, 523, n);
    EXPECT_NEAR(breaks.cost, expected, 1e-9 * expected);
    EXPECT_NEAR(row_breaks_cost(widths, 8, 523, breaks.row_starts), breaks.cost, 1e-9 * expected);
  }
}

TEST(RowWrapping, DivideAndConquerEqualsTheQuadraticProgrammeOnLongComics) {
  // Beyond brute force: hundreds of panels, dozens of rows.
  std::mt19937 rng(65);
  std::uniform_real_distribution<double> width(40, 440);
  for (int trial = 0; trial < 20; ++trial) {
    const int n = 50 + 25 * trial;
    std::vector<double> widths(n);
    for (double& w : widths) w = width(rng);
    const double total = std::accumulate(widths.begin(), widths.end(), 0.0);
    const int rows = std::max(1, static_cast<int>(total / 523) + (trial % 5) - 2);
    SCOPED_TRACE(std::to_string(n) + " panels in " + std::to_string(rows) + " rows");
    const double expected = quadratic_programme_cost(widths, 8, 523, rows);
    EXPECT_NEAR(wrap_rows(widths, 8, 523, rows).cost, expected, 1e-9 * expected);
  }
}

TEST(RowWrapping, JustifiedRowsFillTheWidthWithinTheStretchBound) {
  const struct {
    const char* name;
    std::vector<double> widths;
    std::vector<double> justified;
  } cases[] = {
      // room 200 − 2 × 10 = 180 for 150 of panels: × 1.2.
      {"stretched", {50, 50, 50}, {60, 60, 60}},
      // room 180 for 120: × 1.5 would be needed; capped at 1.25 (ragged).
      {"ragged", {40, 40, 40}, {50, 50, 50}},
      // room 180 for 240: shrunk to fit, × 0.75.
      {"shrunk", {80, 80, 80}, {60, 60, 60}},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const std::vector<double> widths = justify_row(c.widths, 10, 200);
    ASSERT_EQ(widths.size(), c.justified.size());
    for (std::size_t i = 0; i < widths.size(); ++i) EXPECT_DOUBLE_EQ(widths[i], c.justified[i]);
  }
}

}  // namespace
}  // namespace dyncomic
