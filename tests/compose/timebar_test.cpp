#include "dyncomic/compose/timebar.h"

#include <algorithm>
#include <numeric>
#include <random>

#include <gtest/gtest.h>

#include "dyncomic/common/error.h"
#include "dyncomic/compose/complexity_cuts.h"
#include "dyncomic/compose/panel_width.h"

#include "synthetic_tree.h"

namespace dyncomic {
namespace {

using testing::neighbours;
using testing::random_tree;
using testing::tiles_all_frames;
using testing::tree_from_merges;
using testing::walk_tree;

TEST(Timebar, ShorterBarGivesFewerPanelsCoveringEveryFrame) {
  // §6.2, Figure 4: a long bar shows the detailed comic, a short one two
  // snapshots of about half the frames each.
  const SnapshotTree tree = walk_tree();
  const struct {
    double bar;
    std::vector<int> nodes;
  } cases[] = {
      {800, {0, 1, 2, 3, 4, 5, 6, 7}}, {720, {8, 9, 10, 11}}, {600, {12, 13}}, {400, {14}}};
  int previous_panels = 1 << 30;
  for (const auto& c : cases) {
    SCOPED_TRACE("bar " + std::to_string(c.bar));
    const TimebarComic comic = fit_timebar(tree, c.bar, 100);
    EXPECT_EQ(comic.cut.nodes, c.nodes);
    EXPECT_NEAR(comic.mismatch, 0, 1e-12);
    EXPECT_TRUE(tiles_all_frames(tree, comic.cut));
    EXPECT_LT(comic.cut.panel_count(), previous_panels);
    previous_panels = comic.cut.panel_count();
  }
}

TEST(Timebar, WidthsFillTheBarAndLeanTowardsTheFrames) {
  // Leaves 0–2 cover 300, 100 and 100 frames but are equally wide: the bar
  // gives the first panel more room, as far as the stretch bound allows.
  const SnapshotTree tree =
      tree_from_merges({300, 100, 100}, {1, 1, 1}, {{1, 0.5, 2.5}, {0, 0.9, 1.0}});
  const TimebarComic comic = fit_timebar(tree, 300, 100);
  ASSERT_EQ(comic.cut.nodes, (std::vector<int>{0, 1, 2}));
  EXPECT_NEAR(comic.widths[0], 100 * kTimebarMaxStretch, 1e-9);
  EXPECT_NEAR(comic.widths[1], (300 - 100 * kTimebarMaxStretch) / 2, 1e-9);
  EXPECT_NEAR(comic.widths[2], comic.widths[1], 1e-9);
}

TEST(Timebar, NoCutOneStepAwayMatchesBetter) {
  std::mt19937 rng(66);
  std::uniform_real_distribution<double> bar(100, 3000);
  for (const bool grows : {true, false}) {
    for (int trial = 0; trial < 200; ++trial) {
      const SnapshotTree tree =
          random_tree(rng, {.leaves = 1 + trial % 60, .complexity_grows_upwards = grows});
      const double width = bar(rng), height = 60 + trial % 5 * 20;
      SCOPED_TRACE("trial " + std::to_string(trial) + ", bar " + std::to_string(width));
      const TimebarComic comic = fit_timebar(tree, width, height);
      std::string why;
      ASSERT_TRUE(tiles_all_frames(tree, comic.cut, &why)) << why;
      EXPECT_NEAR(comic.mismatch, timebar_mismatch(tree, comic.cut, width, height), 1e-12);
      for (const Cut& other : neighbours(tree, comic.cut))
        EXPECT_GE(timebar_mismatch(tree, other, width, height), comic.mismatch - 1e-9);
      // The widths fill the bar and stay within the stretch bound of the
      // natural widths scaled to the bar.
      ASSERT_EQ(comic.widths.size(), comic.cut.nodes.size());
      const double total = std::accumulate(comic.widths.begin(), comic.widths.end(), 0.0);
      EXPECT_NEAR(total, width, 1e-9 * width);
      const double natural =
          std::accumulate(comic.natural_widths.begin(), comic.natural_widths.end(), 0.0);
      for (std::size_t i = 0; i < comic.widths.size(); ++i) {
        const SnapshotNode& node = tree.nodes[comic.cut.nodes[i]];
        EXPECT_DOUBLE_EQ(comic.natural_widths[i], natural_panel_width(node.aspect, height, width));
        const double base = comic.natural_widths[i] * width / natural;
        EXPECT_GE(comic.widths[i], base / kTimebarMaxStretch * (1 - 1e-9));
        EXPECT_LE(comic.widths[i], base * kTimebarMaxStretch * (1 + 1e-9));
      }
      if (::testing::Test::HasFailure()) return;
    }
  }
}

// Eq. 10 does not make the panel count fall with every shortening of the bar
// (on random trees a bar 3 % shorter has more panels in about 1 % of cases,
// for the exact optimum as for the paper's search), but it does at the ends: a bar no wider
// than any panel shows the root (every panel fills it, and only the root's
// share of the frames is the whole), and a bar far longer than every panel
// shows every leaf (Σ shares² falls with each expansion).
TEST(Timebar, ShortestBarShowsTheRootLongestEveryLeaf) {
  std::mt19937 rng(67);
  for (int trial = 0; trial < 200; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    const SnapshotTree tree = random_tree(rng, {.leaves = 1 + trial % 50});
    const double narrowest = 100 * kMinPanelAspect;
    EXPECT_EQ(fit_timebar(tree, narrowest, 100).cut.nodes, (std::vector<int>{tree.root}));
    EXPECT_EQ(fit_timebar(tree, 1e7, 100).cut.panel_count(), tree.leaf_count());
  }
}

// Every cut of the subtree at `node` (its full-frame comics).
std::vector<Cut> all_cuts(const SnapshotTree& tree, int node) {
  std::vector<Cut> cuts{Cut{{node}}};
  const SnapshotNode& n = tree.nodes[node];
  if (n.is_leaf()) return cuts;
  for (const Cut& left : all_cuts(tree, n.children[0])) {
    for (const Cut& right : all_cuts(tree, n.children[1])) {
      Cut both = left;
      both.nodes.insert(both.nodes.end(), right.nodes.begin(), right.nodes.end());
      cuts.push_back(both);
    }
  }
  return cuts;
}

TEST(Timebar, ChosenComicIsTheBestOfAllCuts) {
  std::mt19937 rng(76);
  std::uniform_real_distribution<double> bar(60, 2500);
  for (int trial = 0; trial < 300; ++trial) {
    const SnapshotTree tree = random_tree(rng, {.leaves = 1 + trial % 12});
    const double width = bar(rng);
    SCOPED_TRACE("trial " + std::to_string(trial) + ", bar " + std::to_string(width));
    double best = 1e300;
    for (const Cut& cut : all_cuts(tree, tree.root))
      best = std::min(best, timebar_mismatch(tree, cut, width, 100));
    EXPECT_NEAR(timebar_mismatch(tree, least_mismatch_cut(tree, width, 100), width, 100), best,
                1e-12);
    EXPECT_NEAR(fit_timebar(tree, width, 100).mismatch, best, 1e-12);
  }
}

TEST(Timebar, PaperSearchStopsWhereNoStepHelps) {
  // From the comic of all leaves (the paper's long bar), and from the comic
  // the previous bar width showed (an interactive time bar being shortened).
  std::mt19937 rng(77);
  for (int trial = 0; trial < 100; ++trial) {
    const SnapshotTree tree = random_tree(rng, {.leaves = 5 + trial % 40});
    SCOPED_TRACE("trial " + std::to_string(trial));
    Cut shown = cut_sequence(tree).back();
    for (double width = 4000; width >= 100; width *= 0.8) {
      const Cut from_leaves = timebar_search(tree, cut_sequence(tree).back(), width, 100);
      shown = timebar_search(tree, shown, width, 100);
      for (const Cut* cut : std::initializer_list<const Cut*>{&from_leaves, &shown}) {
        ASSERT_TRUE(tiles_all_frames(tree, *cut));
        const double mismatch = timebar_mismatch(tree, *cut, width, 100);
        for (const Cut& other : neighbours(tree, *cut))
          EXPECT_GE(timebar_mismatch(tree, other, width, 100), mismatch - 1e-9);
        // The exact optimum is never worse than where the search stops.
        EXPECT_LE(fit_timebar(tree, width, 100).mismatch, mismatch + 1e-12);
      }
    }
  }
}

TEST(Timebar, RefusesEmptyBars) {
  const SnapshotTree tree = walk_tree();
  EXPECT_THROW(fit_timebar(tree, 0, 100), RequestError);
  EXPECT_THROW(fit_timebar(tree, 100, 0), RequestError);
}

}  // namespace
}  // namespace dyncomic
