#include "compose/row_wrapping.h"

#include <algorithm>
#include <cassert>
#include <limits>
#include <numeric>
#include <vector>

namespace dyncomic {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// The dynamic programme of §6.3 over panels 0..n−1. Position j (0..n) is the
// break before panel j; a row (i, j] holds panels i..j−1.
class RowProgramme {
 public:
  RowProgramme(std::span<const double> widths, double gutter, double row_width)
      : n_(static_cast<int>(widths.size())), row_width_(row_width), gutter_(gutter) {
    // reach_[j] = Σ_{m<j} (w_m + gutter): a row (i, j] is reach_[j] − reach_[i] − gutter long.
    reach_.resize(widths.size() + 1, 0.0);
    for (int m = 0; m < n_; ++m) reach_[m + 1] = reach_[m] + widths[m] + gutter;
    current_.assign(widths.size() + 1, kInfinity);
    current_[0] = 0;  // zero rows hold zero panels
    all_panels_.push_back(n_ == 0 ? 0.0 : kInfinity);
  }

  int panel_count() const { return n_; }
  int layers() const { return static_cast<int>(all_panels_.size()) - 1; }

  double row_cost(int i, int j) const {
    const double slack = row_width_ - (reach_[j] - reach_[i] - gutter_);
    return slack * slack;
  }

  // Least cost of all panels in `rows` rows, rows <= layers().
  double best_of_all(int rows) const { return all_panels_[rows]; }

  // Adds the layer of one more row r: best_r[j] = min_i best_{r−1}[i] + cost(i, j).
  // Only the last layer's costs are kept; the splits of every layer are.
  void add_layer() {
    const int r = layers() + 1;
    previous_.swap(current_);
    current_.assign(static_cast<std::size_t>(n_) + 1, kInfinity);
    split_.push_back(std::vector<int>(static_cast<std::size_t>(n_) + 1, -1));
    if (r <= n_) fill(r, r, n_, r - 1, n_ - 1);
    all_panels_.push_back(current_[n_]);
  }

  // The breaks of the best wrapping of all panels in `rows` rows.
  RowBreaks breaks(int rows) const {
    RowBreaks result;
    result.cost = all_panels_[rows];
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
  // Fills current_[j] (layer r) for j in [j_lo, j_hi], knowing that the best split of
  // each lies in [i_lo, i_hi] (monotone splits of Monge costs). Leftmost
  // minima, so the result does not depend on the order of evaluation.
  void fill(int r, int j_lo, int j_hi, int i_lo, int i_hi) {
    if (j_lo > j_hi) return;
    const int j = j_lo + (j_hi - j_lo) / 2;
    double least = kInfinity;
    int split = i_lo;
    for (int i = i_lo; i <= std::min(i_hi, j - 1); ++i) {
      const double cost = previous_[i] + row_cost(i, j);
      if (cost < least) {
        least = cost;
        split = i;
      }
    }
    current_[j] = least;
    split_[r - 1][j] = split;
    fill(r, j_lo, j - 1, i_lo, split);
    fill(r, j + 1, j_hi, split, i_hi);
  }

  int n_;
  double row_width_, gutter_;
  std::vector<double> reach_;
  std::vector<double> previous_, current_;  // best of the first j panels in r − 1, r rows
  std::vector<double> all_panels_;          // [r]: best of all n panels in r rows
  std::vector<std::vector<int>> split_;    // split_[r − 1][j]: start of row r ending at j
};

}  // namespace

RowBreaks wrap_rows(std::span<const double> natural_widths, double gutter, double row_width,
                    int rows) {
  assert(1 <= rows && rows <= static_cast<int>(natural_widths.size()));
  RowProgramme programme(natural_widths, gutter, row_width);
  for (int r = 1; r <= rows; ++r) programme.add_layer();
  return programme.breaks(rows);
}

RowBreaks wrap_rows_any_count(std::span<const double> natural_widths, double gutter,
                              double row_width, int max_rows) {
  const int n = static_cast<int>(natural_widths.size());
  assert(1 <= max_rows && max_rows <= n);
  // With the row count free the layers collapse into one: best[j] = min_i
  // best[i] + cost(i, j). A later break i' that beats an earlier one at some j
  // beats it at every later j too (Monge costs), so the candidates that can
  // still win form a queue, each winning an interval of j found by binary
  // search: O(n log n) in all (Galil & Park 1992).
  std::vector<double> reach(natural_widths.size() + 1, 0.0);
  for (int m = 0; m < n; ++m) reach[m + 1] = reach[m] + natural_widths[m] + gutter;
  const auto row_cost = [&](int i, int j) {
    const double slack = row_width - (reach[j] - reach[i] - gutter);
    return slack * slack;
  };
  std::vector<double> best(natural_widths.size() + 1, kInfinity);
  std::vector<int> split(natural_widths.size() + 1, 0);
  best[0] = 0;
  const auto via = [&](int i, int j) { return best[i] + row_cost(i, j); };
  struct Candidate {
    int split;  // the break before the row
    int from;   // the first row end j it wins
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
      const int at = std::max(back.from, j + 1);
      if (!(via(j, at) < via(back.split, at))) break;
      queue.pop_back();
    }
    if (queue.size() == head) {
      queue.push_back({j, j + 1});
      continue;
    }
    // Else j takes over from the back candidate where it first beats it, if anywhere.
    const Candidate& back = queue.back();
    int low = std::max(back.from, j + 1) + 1, high = n + 1;
    while (low < high) {
      const int mid = low + (high - low) / 2;
      if (via(j, mid) < via(back.split, mid)) {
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
  // The least cost of k rows is convex in k: when the best wrapping needs
  // more rows than allowed, the best within the limit uses all of them.
  if (static_cast<int>(result.row_starts.size()) > max_rows)
    return wrap_rows(natural_widths, gutter, row_width, max_rows);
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
