#include "dyncomic/compose/timebar.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numeric>

#include "dyncomic/common/error.h"
#include "dyncomic/compose/panel_width.h"

namespace dyncomic {
namespace {

// A move of the one-step search must lower Eq. 10 by more than rounding can:
// without this, two cuts of equal mismatch could be swapped back and forth.
constexpr double kLeastImprovement = 1e-12;

// Bisection steps for the stretch factor: each halves the interval, so 200
// reach the resolution of a double from any starting bracket.
constexpr int kStretchBisections = 200;

// The terms of Eq. 10, one per node: what the node adds to the mismatch of
// any cut that shows it.
std::vector<double> mismatch_terms(const SnapshotTree& tree, double bar_width,
                                   double panel_height) {
  const double frames = tree.nodes[tree.root].snapshot.range.size();
  std::vector<double> terms(tree.nodes.size());
  for (std::size_t i = 0; i < tree.nodes.size(); ++i) {
    const SnapshotNode& node = tree.nodes[i];
    const double width = natural_panel_width(node.aspect, panel_height, bar_width);
    const double share_of_frames = node.snapshot.range.size() / frames;
    const double share_of_bar = width / bar_width;
    terms[i] = (share_of_frames - share_of_bar) * (share_of_frames - share_of_bar);
  }
  return terms;
}

// Widths that fill the bar and sit each panel over its frames as far as
// kTimebarMaxStretch allows: width_i = clamp(μ · target_i, base_i / s, base_i · s),
// with base_i the natural width scaled to fill the bar, target_i the bar's
// share of panel i's frames, and μ chosen so the widths sum to the bar.
// The sum is continuous and non-decreasing in μ, below the bar at μ = 0 and
// above it for large μ, so bisection finds μ.
std::vector<double> stretch_towards_frames(const std::vector<double>& natural,
                                           const std::vector<double>& target, double bar_width) {
  const double total = std::accumulate(natural.begin(), natural.end(), 0.0);
  std::vector<double> low(natural.size()), high(natural.size());
  for (std::size_t i = 0; i < natural.size(); ++i) {
    const double base = natural[i] * bar_width / total;
    low[i] = base / kTimebarMaxStretch;
    high[i] = base * kTimebarMaxStretch;
  }
  const auto widths_at = [&](double mu) {
    std::vector<double> widths(natural.size());
    for (std::size_t i = 0; i < natural.size(); ++i)
      widths[i] = std::clamp(mu * target[i], low[i], high[i]);
    return widths;
  };
  const auto sum = [](const std::vector<double>& v) {
    return std::accumulate(v.begin(), v.end(), 0.0);
  };
  double mu_low = 0, mu_high = 1;
  while (sum(widths_at(mu_high)) < bar_width && mu_high < 1e12) mu_high *= 2;
  for (int step = 0; step < kStretchBisections && mu_high - mu_low > 1e-15 * mu_high; ++step) {
    const double mu = 0.5 * (mu_low + mu_high);
    (sum(widths_at(mu)) < bar_width ? mu_low : mu_high) = mu;
  }
  std::vector<double> widths = widths_at(mu_high);
  // What bisection leaves over (a few ulps) goes to the proportions, so the
  // panels end exactly at the bar's end.
  const double scale = bar_width / sum(widths);
  for (double& width : widths) width *= scale;
  return widths;
}

}  // namespace

double timebar_mismatch(const SnapshotTree& tree, const Cut& cut, double bar_width,
                        double panel_height) {
  const std::vector<double> terms = mismatch_terms(tree, bar_width, panel_height);
  double mismatch = 0;
  for (const int node : cut.nodes) mismatch += terms[node];
  return mismatch;
}

Cut least_mismatch_cut(const SnapshotTree& tree, double bar_width, double panel_height) {
  const std::vector<double> terms = mismatch_terms(tree, bar_width, panel_height);
  // Children come before their parents in the node array (snapshot_tree.h).
  std::vector<double> best(tree.nodes.size());
  std::vector<char> split(tree.nodes.size(), 0);  // 1: the best below shows the children
  for (std::size_t i = 0; i < tree.nodes.size(); ++i) {
    const SnapshotNode& node = tree.nodes[i];
    best[i] = terms[i];
    if (node.is_leaf()) continue;
    assert(node.children[0] < static_cast<int>(i) && node.children[1] < static_cast<int>(i));
    const double below = best[node.children[0]] + best[node.children[1]];
    if (below < terms[i]) {
      best[i] = below;
      split[i] = 1;
    }
  }
  Cut cut;
  std::vector<int> stack{tree.root};
  while (!stack.empty()) {
    const int index = stack.back();
    stack.pop_back();
    if (split[index]) {
      stack.push_back(tree.nodes[index].children[1]);
      stack.push_back(tree.nodes[index].children[0]);
    } else {
      cut.nodes.push_back(index);
    }
  }
  return cut;
}

Cut timebar_search(const SnapshotTree& tree, const Cut& start, double bar_width,
                   double panel_height) {
  const std::vector<double> terms = mismatch_terms(tree, bar_width, panel_height);
  std::vector<char> shown(tree.nodes.size(), 0);
  double mismatch = 0;
  for (const int node : start.nodes) {
    shown[node] = 1;
    mismatch += terms[node];
  }
  // Each move lowers Eq. 10, so the search ends.
  for (;;) {
    double best_change = -kLeastImprovement * std::max(1.0, mismatch);
    int best_node = -1;
    for (std::size_t i = 0; i < tree.nodes.size(); ++i) {
      const SnapshotNode& node = tree.nodes[i];
      if (node.is_leaf()) continue;
      const int left = node.children[0], right = node.children[1];
      double change = 0;
      if (shown[i]) {
        change = terms[left] + terms[right] - terms[i];
      } else if (shown[left] && shown[right]) {
        change = terms[i] - terms[left] - terms[right];
      } else {
        continue;
      }
      if (change < best_change) {
        best_change = change;
        best_node = static_cast<int>(i);
      }
    }
    if (best_node < 0) break;
    const SnapshotNode& node = tree.nodes[best_node];
    const char expand = shown[best_node];
    shown[best_node] = !expand;
    shown[node.children[0]] = expand;
    shown[node.children[1]] = expand;
    mismatch += best_change;
  }
  // Depth first through the shown nodes: a node above them shows its children.
  Cut cut;
  std::vector<int> stack{tree.root};
  while (!stack.empty()) {
    const int index = stack.back();
    stack.pop_back();
    if (shown[index]) {
      cut.nodes.push_back(index);
    } else {
      assert(!tree.nodes[index].is_leaf());
      stack.push_back(tree.nodes[index].children[1]);
      stack.push_back(tree.nodes[index].children[0]);
    }
  }
  return cut;
}

TimebarComic fit_timebar(const SnapshotTree& tree, double bar_width, double panel_height) {
  if (!(bar_width > 0) || !std::isfinite(bar_width))
    throw RequestError("timebar_width", "the time bar must be longer than 0");
  if (!(panel_height > 0) || !std::isfinite(panel_height))
    throw RequestError("panel_height", "panels must be higher than 0");
  TimebarComic comic;
  comic.cut = timebar_search(tree, least_mismatch_cut(tree, bar_width, panel_height), bar_width,
                             panel_height);
  const std::vector<double> terms = mismatch_terms(tree, bar_width, panel_height);
  const double frames = tree.nodes[tree.root].snapshot.range.size();
  std::vector<double> target;
  for (const int index : comic.cut.nodes) {
    const SnapshotNode& node = tree.nodes[index];
    comic.natural_widths.push_back(natural_panel_width(node.aspect, panel_height, bar_width));
    target.push_back(bar_width * node.snapshot.range.size() / frames);
    comic.mismatch += terms[index];
  }
  comic.widths = stretch_towards_frames(comic.natural_widths, target, bar_width);
  return comic;
}

}  // namespace dyncomic
