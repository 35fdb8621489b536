// Balance report of the snapshot tree (docs/method.md, "Balance at any length").
//
//   tree_balance [--check] [--prefix-minutes M,M,...] FILE.bvh...
//
// For every motion: frames, duration, leaves, depth (against 4·log2 of the
// leaves), the time build_snapshot_tree takes (wall and CPU, loading not
// included), the root's split, the balance of the comics of §6.1 — for
// k = 2, 4, ..., 64 (up to the leaf count) the share of the frames in the
// largest panel of the comic of k panels (cut_with_panels), times k: 1 is an
// even split, k the whole motion in one panel — and the panel count of the
// default comic (cut_by_threshold at kDefaultComplexityThreshold).
//
// Over several motions it also prints how share × k is distributed, for each
// k over the motions with at least 2k leaves, and the default comics' panel
// counts.
//
// --prefix-minutes 1,2,5: the same for the first 1, 2 and 5 minutes of each
// motion (those that are longer), so that the default comic's growth with
// duration can be read off one long capture.
//
// --check: exit 1 unless every motion (and prefix) has a depth of at most
// 4·log2(leaves) and share × k ≤ 3 for every k up to 64 and its leaf count.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "dyncomic/compose/complexity_cuts.h"
#include "dyncomic/compose/page_planner.h"
#include "dyncomic/motion/load.h"
#include "dyncomic/tree/tree_builder.h"
#include "dyncomic/tree/tree_json.h"

namespace {

using namespace dyncomic;

constexpr int kPanelCounts[] = {2, 4, 8, 16, 32, 64};
constexpr double kMaxShareTimesPanels = 3;  // the largest panel holds at most 3/k of the frames
constexpr double kMaxDepthPerLog2Leaves = 4;

double quantile(std::vector<double> values, double q) {
  std::sort(values.begin(), values.end());
  const double position = q * static_cast<double>(values.size() - 1);
  return values[static_cast<std::size_t>(std::lround(position))];
}

// The first `frames` frames of `poses` (body height and axes as judged on
// the whole, as `--frames` does).
Poses prefix(const Poses& poses, int frames) {
  Poses part = poses;
  part.frame_count = frames;
  part.positions.resize(static_cast<std::size_t>(frames) *
                        static_cast<std::size_t>(poses.joint_count()));
  return part;
}

struct Report {
  int leaves = 0, depth = 0, default_panels = 0;
  int internal_pairs = 0, inverted_pairs = 0;  // parent and child both internal; child more complex
  int shortening_breaks =
      0;  // comics where a collapsible node is less complex than the last expanded
  std::vector<double> share_times_k;  // per kPanelCounts entry that fits
  bool ok = true;
};

Report report(const std::string& name, const Poses& poses) {
  const auto wall0 = std::chrono::steady_clock::now();
  const std::clock_t cpu0 = std::clock();
  const SnapshotTree tree = build_snapshot_tree(poses, analyze_body(poses));
  const double cpu = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();

  Report r;
  r.leaves = tree.leaf_count();
  r.depth = tree_depth(tree);
  const double depth_bound = kMaxDepthPerLog2Leaves * std::log2(std::max(r.leaves, 2));
  r.ok = r.depth <= depth_bound;
  const std::vector<int> order = expansion_order(tree);
  std::string shares;
  for (const int k : kPanelCounts) {
    if (k > r.leaves) break;
    const Cut cut = cut_after_expansions(tree, order, k - 1);
    int largest = 0;
    for (const int node : cut.nodes)
      largest = std::max(largest, tree.nodes[node].snapshot.range.size());
    const double share = static_cast<double>(largest) / tree.frame_count * k;
    r.share_times_k.push_back(share);
    r.ok = r.ok && share <= kMaxShareTimesPanels;
    char text[32];
    std::snprintf(text, sizeof text, " %d:%.2f", k, share);
    shares += text;
  }
  r.default_panels = cut_by_threshold(tree, kDefaultComplexityThreshold).panel_count();
  // §6.1's shortening rule: the comic of k panels comes from that of k + 1 by
  // collapsing the collapsible node (both children shown) of least
  // complexity. Along the lengthening sequence it is the node expanded last;
  // count the comics where some other collapsible node is less complex (none
  // where no child is more complex than its parent, docs/composition.md).
  std::multiset<double> collapsible;
  std::vector<char> shown(tree.nodes.size(), 0);
  shown[static_cast<std::size_t>(tree.root)] = 1;
  for (const int expanded : order) {
    const SnapshotNode& node = tree.nodes[expanded];
    shown[static_cast<std::size_t>(expanded)] = 0;
    for (const int child : node.children) shown[static_cast<std::size_t>(child)] = 1;
    if (node.parent >= 0) {
      const auto siblings = tree.nodes[node.parent].children;
      const int sibling = siblings[0] == expanded ? siblings[1] : siblings[0];
      if (shown[static_cast<std::size_t>(sibling)])
        collapsible.erase(collapsible.find(*tree.nodes[node.parent].complexity));
    }
    collapsible.insert(*node.complexity);
    r.shortening_breaks += *collapsible.begin() < *node.complexity;
  }
  for (const SnapshotNode& node : tree.nodes) {
    if (node.is_leaf()) continue;
    for (const int child : node.children) {
      if (tree.nodes[child].is_leaf()) continue;
      ++r.internal_pairs;
      r.inverted_pairs += *tree.nodes[child].complexity > *node.complexity;
    }
  }
  const SnapshotNode& root = tree.nodes[tree.root];
  const double root_split =
      root.is_leaf() ? 1.0
                     : static_cast<double>(tree.nodes[root.children[0]].snapshot.range.size()) /
                           tree.frame_count;
  std::printf(
      "%s: %d frames, %.1f s, %d leaves, depth %d (bound %.0f), built in %.2f s (%.2f s CPU), "
      "root split %.3f | share x k%s | default comic %d panels | children more complex than "
      "their parent: %d of %d; shortening not by least complexity: %d of %d comics%s\n",
      name.c_str(), poses.frame_count, poses.duration(), r.leaves, r.depth, depth_bound, wall, cpu,
      root_split, shares.c_str(), r.default_panels, r.inverted_pairs, r.internal_pairs,
      r.shortening_breaks, r.leaves - 1, r.ok ? "" : " | FAILS A BOUND");
  std::fflush(stdout);
  return r;
}

std::string base_name(const std::string& path) { return path.substr(path.find_last_of('/') + 1); }

}  // namespace

int main(int argc, char** argv) {
  bool check = false;
  std::vector<double> prefix_minutes;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--check") {
      check = true;
    } else if (arg == "--prefix-minutes" && i + 1 < argc) {
      std::stringstream list(argv[++i]);
      for (std::string m; std::getline(list, m, ',');) prefix_minutes.push_back(std::stod(m));
    } else {
      files.push_back(arg);
    }
  }
  if (files.empty()) {
    std::fprintf(stderr, "usage: %s [--check] [--prefix-minutes M,M,...] FILE.bvh...\n", argv[0]);
    return 2;
  }

  std::printf("default comic: combining complexity below %g collapsed\n",
              kDefaultComplexityThreshold);
  std::vector<std::vector<double>> by_k(std::size(kPanelCounts));
  std::vector<double> default_panels;
  bool ok = true;
  long inverted = 0, pairs = 0, breaks = 0, comics = 0;
  for (const std::string& file : files) {
    const Poses poses = load_motion(file).poses;
    for (const double minutes : prefix_minutes) {
      const int frames = static_cast<int>(std::lround(minutes * 60 / poses.frame_time));
      if (frames >= poses.frame_count) continue;
      char name[64];
      std::snprintf(name, sizeof name, "  first %g min", minutes);
      ok = report(name, prefix(poses, frames)).ok && ok;
    }
    const Report r = report(base_name(file), poses);
    ok = r.ok && ok;
    for (std::size_t i = 0; i < r.share_times_k.size(); ++i)
      if (r.leaves >= 2 * kPanelCounts[i]) by_k[i].push_back(r.share_times_k[i]);
    default_panels.push_back(r.default_panels);
    inverted += r.inverted_pairs;
    pairs += r.internal_pairs;
    breaks += r.shortening_breaks;
    comics += r.leaves - 1;
  }

  if (files.size() > 1) {
    std::printf("%zu motions; largest panel's share x k (motions with at least 2k leaves):\n",
                files.size());
    for (std::size_t i = 0; i < by_k.size(); ++i) {
      if (by_k[i].empty()) continue;
      const auto over = std::count_if(by_k[i].begin(), by_k[i].end(),
                                      [](double s) { return s > kMaxShareTimesPanels; });
      std::printf(
          "  k = %2d: %3zu motions, median %.2f, 75%% %.2f, 90%% %.2f, max %.2f; over %g: %td\n",
          kPanelCounts[i], by_k[i].size(), quantile(by_k[i], 0.5), quantile(by_k[i], 0.75),
          quantile(by_k[i], 0.9), quantile(by_k[i], 1), kMaxShareTimesPanels, over);
    }
    const auto ones = std::count(default_panels.begin(), default_panels.end(), 1.0);
    std::printf(
        "default comic panels: 10%% %.0f, 25%% %.0f, median %.0f, 75%% %.0f, 90%% %.0f, max %.0f; "
        "one panel: %td motions\n",
        quantile(default_panels, 0.1), quantile(default_panels, 0.25),
        quantile(default_panels, 0.5), quantile(default_panels, 0.75),
        quantile(default_panels, 0.9), quantile(default_panels, 1), ones);
    std::printf("internal children more complex than their parent: %ld of %ld\n", inverted, pairs);
    std::printf("comics not shortened by collapsing the least complex node: %ld of %ld\n", breaks,
                comics);
  }
  if (check) std::printf(ok ? "PASS every bound\n" : "FAIL a bound (see above)\n");
  return check && !ok ? 1 : 0;
}
