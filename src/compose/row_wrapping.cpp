#include "dyncomic/compose/row_wrapping.h"

#include <algorithm>
#include <cassert>
#include <limits>
#include <numeric>
#include <vector>

namespace dyncomic {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// The §6.3 cost of rows of panels 0..n−1. Position j (0..n) is the break
// before panel j; the row (i, j] holds panels i..j−1. A row whose panels
// would have to shrink below `min_scale` to fit is not allowed (infinite
// cost). Both the cost, (row_width − L)², and the wall are convex functions
// of sums over the row's panels (its length L; its length with the panels
// shrunk), so the costs stay Monge.
class RowCosts {
 public:
  RowCosts(std::span<const double> widths, double gutter, double row_width, double min_scale)
      : row_width_(row_width), gutter_(gutter) {
    // reach_[j] = Σ_{m<j} (w_m + gutter): the row (i, j] is reach_[j] − reach_[i] − gutter
    // long; shrunk_ the same with every panel shrunk by min_scale.
    reach_.resize(widths.size() + 1, 0.0);
    shrunk_.resize(widths.size() + 1, 0.0);
    for (std::size_t m = 0; m < widths.size(); ++m) {
      reach_[m + 1] = reach_[m] + widths[m] + gutter;
      shrunk_[m + 1] = shrunk_[m] + widths[m] * min_scale + gutter;
    }
    limited_ = min_scale > 0;
  }

  int panel_count() const { return static_cast<int>(reach_.size()) - 1; }

  double operator()(int i, int j) const {
    if (limited_ && shrunk_[j] - shrunk_[i] - gutter_ > row_width_) return kInfinity;
    const double length = reach_[j] - reach_[i] - gutter_;
    return (row_width_ - length) * (row_width_ - length);
  }

 private:
  double row_width_, gutter_;
  bool limited_ = false;
  std::vector<double> reach_, shrunk_;
};

// The layered programme for a fixed number of rows: layer r holds the least
// cost of the first j panels in r rows.
class RowLayers {
 public:
  explicit RowLayers(const RowCosts& costs) : costs_(costs), n_(costs.panel_count()) {
    current_.assign(static_cast<std::size_t>(n_) + 1, kInfinity);
    current_[0] = 0;  // zero rows hold zero panels
  }

  // Adds the layer of one more row r: best_r[j] = min_i best_{r−1}[i] + cost(i, j).
  // Only the last layer's costs are kept; the splits of every layer are.
  void add_layer() {
    const int r = static_cast<int>(split_.size()) + 1;
    previous_.swap(current_);
    current_.assign(static_cast<std::size_t>(n_) + 1, kInfinity);
    split_.push_back(std::vector<int>(static_cast<std::size_t>(n_) + 1, -1));
    if (r <= n_) fill(r, r, n_, r - 1, n_ - 1);
  }

  // The least cost of all panels in the rows added so far (infinite when no
  // wrapping is allowed).
  double cost() const { return current_[n_]; }

  // The breaks of the best wrapping of all panels in the rows added so far;
  // only when cost() is finite (else the splits lead nowhere).
  RowBreaks breaks() const {
    assert(cost() < kInfinity);
    const int rows = static_cast<int>(split_.size());
    RowBreaks result;
    result.cost = current_[n_];
    result.row_starts.resize(rows);
    int j = n_;
    for (int r = rows; r >= 1; --r) {
      j = split_[r - 1][j];
      result.row_starts[r - 1] = j;
    }
    assert(j == 0);
    return result;
  }

 private:
  // Fills current_[j] of layer r for j in [j_lo, j_hi], knowing that the best
  // split of each lies in [i_lo, i_hi] (splits of Monge costs never move left
  // as j grows). Leftmost minima, so the result does not depend on the order of
  // evaluation. Where no split is allowed (too many panels for r rows within
  // the shrink limit, and so for every later j) the split bound is left open.
  void fill(int r, int j_lo, int j_hi, int i_lo, int i_hi) {
    if (j_lo > j_hi) return;
    const int j = j_lo + (j_hi - j_lo) / 2;
    double least = kInfinity;
    int split = -1;
    for (int i = i_lo; i <= std::min(i_hi, j - 1); ++i) {
      const double cost = previous_[i] + costs_(i, j);
      if (cost < least) {
        least = cost;
        split = i;
      }
    }
    if (split < 0) split = std::min(i_hi, j - 1);
    current_[j] = least;
    split_[r - 1][j] = split;
    fill(r, j_lo, j - 1, i_lo, split);
    fill(r, j + 1, j_hi, split, i_hi);
  }

  const RowCosts& costs_;
  int n_;
  std::vector<double> previous_, current_;  // best of the first j panels in r − 1, r rows
  std::vector<std::vector<int>> split_;     // split_[r − 1][j]: start of row r ending at j
};

// The programme with the row count free: best[j] = min_i best[i] + cost(i, j),
// one layer for all row counts. A later break i' that beats an earlier one i
// at some row end j beats it at every later j too (Monge costs; and once i's
// row is too long to shrink into the width, at every later j as well), so the breaks that can still
// win form a queue, each winning an interval of row ends found by binary
// search: O(n log n) (Galil & Park 1992).
RowBreaks wrap_free(const RowCosts& cost) {
  const int n = cost.panel_count();
  std::vector<double> best(static_cast<std::size_t>(n) + 1, kInfinity);
  std::vector<int> split(static_cast<std::size_t>(n) + 1, 0);
  best[0] = 0;
  const auto via = [&](int i, int j) { return best[i] + cost(i, j); };
  // Whether break `later` wins row end j over break `earlier`.
  const auto wins = [&](int later, int earlier, int j) {
    const double earlier_cost = via(earlier, j);
    return via(later, j) < earlier_cost || earlier_cost == kInfinity;
  };
  struct Candidate {
    int split;  // the break before the row
    int from;   // the first row end it wins
  };
  std::vector<Candidate> queue{{0, 1}};
  std::size_t head = 0;
  for (int j = 1; j <= n; ++j) {
    while (head + 1 < queue.size() && queue[head + 1].from <= j) ++head;
    split[j] = queue[head].split;
    best[j] = via(split[j], j);
    if (j == n) break;
    // Break j as a candidate for the row ends after it: the candidates at the
    // queue's back that it beats where they would start winning never win.
    while (queue.size() > head) {
      const Candidate& back = queue.back();
      if (!wins(j, back.split, std::max(back.from, j + 1))) break;
      queue.pop_back();
    }
    if (queue.size() == head) {
      queue.push_back({j, j + 1});
      continue;
    }
    // Else j takes over from the back candidate where it first beats it, if anywhere.
    const int earlier = queue.back().split;
    int low = std::max(queue.back().from, j + 1) + 1, high = n + 1;
    while (low < high) {
      const int mid = low + (high - low) / 2;
      if (wins(j, earlier, mid)) {
        high = mid;
      } else {
        low = mid + 1;
      }
    }
    if (low <= n) queue.push_back({j, low});
  }
  RowBreaks result;
  for (int j = n; j > 0; j = split[j]) result.row_starts.push_back(split[j]);
  std::reverse(result.row_starts.begin(), result.row_starts.end());
  result.cost = best[n];
  return result;
}

}  // namespace

RowBreaks wrap_rows(std::span<const double> natural_widths, double gutter, double row_width,
                    int rows, double min_row_scale) {
  assert(1 <= rows && rows <= static_cast<int>(natural_widths.size()));
  const RowCosts costs(natural_widths, gutter, row_width, min_row_scale);
  RowLayers layers(costs);
  for (int r = 1; r <= rows; ++r) layers.add_layer();
  if (layers.cost() < kInfinity) return layers.breaks();
  // No wrapping keeps every row within the shrink limit: the best one
  // without it, at the infinite cost that says so.
  RowBreaks unlimited = wrap_rows(natural_widths, gutter, row_width, rows, 0);
  unlimited.cost = kInfinity;
  return unlimited;
}

RowBreaks wrap_rows_any_count(std::span<const double> natural_widths, double gutter,
                              double row_width, int max_rows, double min_row_scale) {
  assert(1 <= max_rows && max_rows <= static_cast<int>(natural_widths.size()));
  const RowCosts costs(natural_widths, gutter, row_width, min_row_scale);
  RowBreaks result = wrap_free(costs);
  if (!(result.cost < kInfinity)) {
    // As wrap_rows: the best wrapping without the shrink limit, at infinite cost.
    result = wrap_rows_any_count(natural_widths, gutter, row_width, max_rows, 0);
    result.cost = kInfinity;
    return result;
  }
  // The least cost of k rows is convex in k: when the best wrapping needs
  // more rows than allowed, the best within the limit uses all of them.
  if (static_cast<int>(result.row_starts.size()) > max_rows)
    return wrap_rows(natural_widths, gutter, row_width, max_rows, min_row_scale);
  return result;
}

double row_breaks_cost(std::span<const double> natural_widths, double gutter, double row_width,
                       std::span<const int> row_starts) {
  double cost = 0;
  for (std::size_t r = 0; r < row_starts.size(); ++r) {
    const int first = row_starts[r];
    const int end =
        r + 1 < row_starts.size() ? row_starts[r + 1] : static_cast<int>(natural_widths.size());
    double length = gutter * (end - first - 1);
    for (int m = first; m < end; ++m) length += natural_widths[m];
    cost += (row_width - length) * (row_width - length);
  }
  return cost;
}

std::vector<double> justify_row(std::span<const double> natural_widths, double gutter,
                                double row_width) {
  const double total = std::accumulate(natural_widths.begin(), natural_widths.end(), 0.0);
  const double room =
      std::max(0.0, row_width - gutter * (static_cast<double>(natural_widths.size()) - 1));
  const double scale = total > 0 ? std::min(room / total, kMaxRowStretch) : 0.0;
  std::vector<double> widths(natural_widths.begin(), natural_widths.end());
  for (double& width : widths) width *= scale;
  return widths;
}

}  // namespace dyncomic
