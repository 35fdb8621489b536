// Candidate merge criteria for the snapshot tree, measured side by side
// (docs/method.md, "Balance at any length": the tables there come from here).
//
//   tree_criteria [-c SPEC]... [--thresholds T,T,...] FILE.bvh...
//
// Each SPEC is a merge criterion: comma-separated key=value terms added to
//   C = w1 C'plane + w2 C'pose,
// then the greedy bottom-up merging of §5.2 (tree_builder.h) is run with it.
//   w1, w2          the weights of C'plane and C'pose (0.5 and 1 unless given)
//   pose=eq4        C_pose as Eq. 4 (default): the two directed means summed
//   pose=frames     2 × the frame-weighted mean of the two directions
//   pose=max        2 × the larger of the two directions
//   printed=W       W × Eq. 5 and 8 as printed: 1 − exp(−σ2 |‖a‖ − ‖b‖|), σ2 = 1/s
//   relative=W      W × |‖a‖ − ‖b‖| / (‖a‖ + ‖b‖)
//   log_ratio=W     W × |log2(‖a‖ / ‖b‖)|
//   doublings=W     W × log2(1 + (‖a‖ + ‖b‖) / tau): the tree's own C'length
//   saturating=W    W × (1 − (1 + (‖a‖ + ‖b‖) / tau)^−sigma)
//   tau=S, sigma=X  for the two above (5 s and 0.25 unless given)
//   ratio_bound=R   a pair whose longer side is over R × the shorter merges
//                   only when no other pair is left
// Durations in seconds. The SPEC "library" is the tree stage's criterion
// (combining_complexity.h); its trees are checked to be build_snapshot_tree's,
// node for node. Without -c: "printed=0.01" (the paper as printed) and "library".
//
// Per motion and criterion: leaves, depth, root split, the largest panel's
// share × k of the comic of k panels (§6.1; 1 is an even split) for k = 2, 4,
// ..., 64, and the default comic's panel count at each threshold. Over several
// motions, the distributions instead (share × k over the motions with at
// least 2k leaves). Snapshots and C_pose are computed once per duration and
// pair and shared by all criteria.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <optional>
#include <queue>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "dyncomic/compose/complexity_cuts.h"
#include "dyncomic/compose/page_planner.h"
#include "dyncomic/motion/load.h"
#include "dyncomic/snapshot/body_model.h"
#include "dyncomic/snapshot/pose_distance.h"
#include "dyncomic/snapshot/segmentation.h"
#include "dyncomic/snapshot/snapshot_builder.h"
#include "dyncomic/tree/combining_complexity.h"
#include "dyncomic/tree/tree_builder.h"
#include "dyncomic/tree/tree_json.h"

namespace {

using namespace dyncomic;

constexpr int kPanelCounts[] = {2, 4, 8, 16, 32, 64};

struct Criterion {
  std::string spec;
  std::map<std::string, double> value{
      {"w1", kPlaneWeight}, {"w2", kPoseWeight}, {"tau", kLengthScale}, {"sigma", 0.25}};
  std::string pose = "eq4";
  bool library = false;
  double operator[](const std::string& key) const {
    const auto it = value.find(key);
    return it == value.end() ? 0.0 : it->second;
  }
};

Criterion parse(const std::string& spec) {
  Criterion c;
  c.spec = spec;
  if (spec == "library") {
    c.library = true;
    return c;
  }
  std::stringstream terms(spec);
  for (std::string term; std::getline(terms, term, ',');) {
    const auto eq = term.find('=');
    const std::string key = term.substr(0, eq), text = term.substr(eq + 1);
    static const char* keys[] = {"w1",        "w2",  "printed",    "relative", "log_ratio",
                                 "doublings", "tau", "saturating", "sigma",    "ratio_bound"};
    if (key == "pose" && (text == "eq4" || text == "frames" || text == "max")) {
      c.pose = text;
    } else if (eq != std::string::npos &&
               std::find(std::begin(keys), std::end(keys), key) != std::end(keys)) {
      c.value[key] = std::stod(text);
    } else {
      std::fprintf(stderr, "unknown term '%s' in '%s'\n", term.c_str(), spec.c_str());
      std::exit(2);
    }
  }
  return c;
}

// One motion with what every criterion shares: leaves, the snapshot context,
// and caches of snapshots (per duration) and directed C_pose (per pair).
struct Motion {
  Poses poses;
  BodyAnalysis analysis;
  const BodyModel& body = analysis.body;
  const PoseClouds& clouds = analysis.clouds;
  std::vector<FrameRange> leaves;
  std::vector<int> pool;
  std::optional<SnapshotContext> context;
  std::map<std::pair<int, int>, SnapshotNode> snapshots;
  std::map<std::tuple<int, int, int, int>, double> directed;

  Motion(const Motion&) = delete;  // body, clouds and context point into it
  explicit Motion(Poses p) : poses(std::move(p)) {
    analysis = analyze_body(poses);
    leaves = segment_monotonic(poses, body);
    pool.push_back(0);
    for (const FrameRange& leaf : leaves)
      if (leaf.last != 0) pool.push_back(leaf.last);
    context.emplace(analysis, pool);
    const EntireView entire = find_entire_view(poses, *context);
    context->entire_view = entire.direction;
    context->top_view_up = entire.top_view_up;
  }
  const SnapshotNode& node(FrameRange range) {
    auto [it, added] = snapshots.try_emplace({range.first, range.last});
    if (added) {
      it->second.snapshot = make_snapshot(poses, range, *context);
      it->second.aspect = scene_aspect(poses, body, it->second.snapshot);
    }
    return it->second;
  }
  double directed_pose(FrameRange from, FrameRange to) {
    auto [it, added] = directed.try_emplace({from.first, from.last, to.first, to.last}, 0.0);
    if (added) it->second = directed_pose_complexity(clouds, from, to);
    return it->second;
  }
};

double cost(Motion& m, const Criterion& c, FrameRange a, FrameRange b) {
  const double ta = a.size() * m.poses.frame_time, tb = b.size() * m.poses.frame_time;
  const double ab = m.directed_pose(a, b), ba = m.directed_pose(b, a);
  const double plane =
      plane_term(m.node(a).snapshot.view_direction, m.node(b).snapshot.view_direction);
  if (c.library) {
    // combining_complexity's sum, term for term, so that ties break as there.
    return kPlaneWeight * plane + kPoseWeight * pose_term(ab + ba) +
           kLengthWeight * length_term(a, b, m.poses.frame_time);
  }
  double raw_pose = ab + ba;
  if (c.pose == "frames") raw_pose = 2 * (ta * ab + tb * ba) / (ta + tb);
  if (c.pose == "max") raw_pose = 2 * std::max(ab, ba);
  const double sum = ta + tb;
  double total = c["w1"] * plane + c["w2"] * pose_term(raw_pose);
  total += c["printed"] * (1 - std::exp(-std::abs(ta - tb)));
  total += c["relative"] * std::abs(ta - tb) / sum;
  total += c["log_ratio"] * std::abs(std::log2(ta / tb));
  total += c["doublings"] * std::log2(1 + sum / c["tau"]);
  total += c["saturating"] * (1 - std::pow(1 + sum / c["tau"], -c["sigma"]));
  if (c["ratio_bound"] > 0 && std::max(ta, tb) > c["ratio_bound"] * std::min(ta, tb)) total += 1000;
  return total;
}

// tree_builder.cpp's greedy merging with another cost.
SnapshotTree build(Motion& m, const Criterion& c) {
  SnapshotTree tree;
  tree.frame_count = m.poses.frame_count;
  tree.frame_time = m.poses.frame_time;
  tree.key_frame_pool = m.pool;
  const int leaf_count = static_cast<int>(m.leaves.size());
  const int node_count = 2 * leaf_count - 1;
  for (const FrameRange& leaf : m.leaves) tree.nodes.push_back(m.node(leaf));
  std::vector<int> prev(static_cast<std::size_t>(node_count), -1);
  std::vector<int> next(static_cast<std::size_t>(node_count), -1);
  std::vector<char> live(static_cast<std::size_t>(node_count), 0);
  for (int i = 0; i < leaf_count; ++i)
    prev[i] = i - 1, next[i] = i + 1 < leaf_count ? i + 1 : -1, live[i] = 1;
  using Candidate = std::tuple<double, int, int, int>;  // cost, first frame, left, right
  std::priority_queue<Candidate, std::vector<Candidate>, std::greater<>> queue;
  const auto consider = [&](int left, int right) {
    if (left < 0 || right < 0) return;
    const FrameRange a = tree.nodes[left].snapshot.range, b = tree.nodes[right].snapshot.range;
    queue.emplace(cost(m, c, a, b), a.first, left, right);
  };
  for (int i = 0; i + 1 < leaf_count; ++i) consider(i, i + 1);
  while (!queue.empty()) {
    const auto [total, first, left, right] = queue.top();
    queue.pop();
    if (!live[left] || !live[right] || next[left] != right) continue;
    tree.nodes.push_back(m.node({first, tree.nodes[right].snapshot.range.last}));
    const int merged = static_cast<int>(tree.nodes.size()) - 1;
    tree.nodes[merged].children = {left, right};
    tree.nodes[merged].complexity = total;
    tree.nodes[left].parent = tree.nodes[right].parent = merged;
    live[left] = live[right] = 0;
    live[merged] = 1;
    prev[merged] = prev[left];
    next[merged] = next[right];
    if (prev[merged] >= 0) next[prev[merged]] = merged;
    if (next[merged] >= 0) prev[next[merged]] = merged;
    consider(prev[merged], merged);
    consider(merged, next[merged]);
  }
  tree.root = static_cast<int>(tree.nodes.size()) - 1;
  return tree;
}

double quantile(std::vector<double> values, double q) {
  std::sort(values.begin(), values.end());
  return values[static_cast<std::size_t>(std::lround(q * static_cast<double>(values.size() - 1)))];
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<Criterion> criteria;
  std::vector<double> thresholds{kDefaultComplexityThreshold};
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "-c" && i + 1 < argc) {
      criteria.push_back(parse(argv[++i]));
    } else if (arg == "--thresholds" && i + 1 < argc) {
      thresholds.clear();
      std::stringstream list(argv[++i]);
      for (std::string t; std::getline(list, t, ',');) thresholds.push_back(std::stod(t));
    } else {
      files.push_back(arg);
    }
  }
  if (files.empty()) {
    std::fprintf(stderr, "usage: %s [-c SPEC]... [--thresholds T,T,...] FILE.bvh...\n", argv[0]);
    return 2;
  }
  if (criteria.empty()) criteria = {parse("printed=0.01"), parse("library")};

  struct Totals {
    std::vector<std::vector<double>> share_by_k{std::size(kPanelCounts)};
    std::vector<std::vector<double>> panels_by_threshold;
  };
  std::vector<Totals> totals(criteria.size());
  for (Totals& t : totals) t.panels_by_threshold.resize(thresholds.size());
  int status = 0;
  for (const std::string& file : files) {
    Motion motion(load_motion(file).poses);
    const int leaves = static_cast<int>(motion.leaves.size());
    for (std::size_t ci = 0; ci < criteria.size(); ++ci) {
      const SnapshotTree tree = build(motion, criteria[ci]);
      if (criteria[ci].library) {
        const SnapshotTree built = build_snapshot_tree(motion.poses, motion.analysis);
        bool same = built.nodes.size() == tree.nodes.size();
        for (std::size_t i = 0; same && i < tree.nodes.size(); ++i)
          same = built.nodes[i].snapshot.range == tree.nodes[i].snapshot.range &&
                 built.nodes[i].children == tree.nodes[i].children;
        if (!same) {
          std::fprintf(stderr, "%s: the 'library' criterion is not build_snapshot_tree's\n",
                       file.c_str());
          status = 1;
        }
      }
      const std::vector<int> order = expansion_order(tree);
      std::string shares, panels;
      for (std::size_t ki = 0; ki < std::size(kPanelCounts); ++ki) {
        const int k = kPanelCounts[ki];
        if (k > leaves) break;
        int largest = 0;
        for (const int node : cut_after_expansions(tree, order, k - 1).nodes)
          largest = std::max(largest, tree.nodes[node].snapshot.range.size());
        const double share = static_cast<double>(largest) / tree.frame_count * k;
        if (leaves >= 2 * k) totals[ci].share_by_k[ki].push_back(share);
        char text[32];
        std::snprintf(text, sizeof text, " %d:%.2f", k, share);
        shares += text;
      }
      for (std::size_t ti = 0; ti < thresholds.size(); ++ti) {
        const int n = cut_by_threshold(tree, thresholds[ti]).panel_count();
        totals[ci].panels_by_threshold[ti].push_back(n);
        panels += " " + std::to_string(n);
      }
      const SnapshotNode& root = tree.nodes[tree.root];
      const double split =
          root.is_leaf() ? 1.0
                         : static_cast<double>(tree.nodes[root.children[0]].snapshot.range.size()) /
                               tree.frame_count;
      if (files.size() == 1)
        std::printf(
            "%-28s %d leaves, depth %4d, root split %.3f | share x k%s | default panels%s\n",
            criteria[ci].spec.c_str(), leaves, tree_depth(tree), split, shares.c_str(),
            panels.c_str());
    }
  }
  if (files.size() > 1) {
    for (std::size_t ci = 0; ci < criteria.size(); ++ci) {
      std::printf("%s (%zu motions)\n", criteria[ci].spec.c_str(), files.size());
      for (std::size_t ki = 0; ki < std::size(kPanelCounts); ++ki) {
        const std::vector<double>& s = totals[ci].share_by_k[ki];
        if (s.empty()) continue;
        std::printf(
            "  share x k, k = %2d: %3zu motions, median %.2f, 90%% %.2f, max %.2f, over 3: %td\n",
            kPanelCounts[ki], s.size(), quantile(s, 0.5), quantile(s, 0.9), quantile(s, 1),
            std::count_if(s.begin(), s.end(), [](double x) { return x > 3; }));
      }
      for (std::size_t ti = 0; ti < thresholds.size(); ++ti) {
        const std::vector<double>& n = totals[ci].panels_by_threshold[ti];
        std::printf(
            "  default comic at %.2f: panels 10%% %.0f, median %.0f, 90%% %.0f, max %.0f; one "
            "panel: %td motions\n",
            thresholds[ti], quantile(n, 0.1), quantile(n, 0.5), quantile(n, 0.9), quantile(n, 1),
            std::count(n.begin(), n.end(), 1.0));
      }
    }
  }
  return status;
}
