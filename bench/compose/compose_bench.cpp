// Planning pages from a built snapshot tree (the target: a 10-minute 120 fps
// motion's pages in under 1 s). The tree is built before timing starts.
//
// The real long motion is read from $DYNCOMIC_LONG_MOTION, default
// /tmp/long.bvh, made with
//   python3 bench/concat_bvh.py /tmp/long.bvh ../shared/data/cmu-131/*.bvh --repeat 25
// (83,575 frames at 120 fps, 11.6 minutes); its benchmarks are skipped, saying
// so, where the file is absent.
//
// Synthetic trees stand for a 10-minute motion at 120 fps: 72,000 frames in
// 3,000 leaves of 24 frames (0.2 s, a short monotonic segment), merged at
// random adjacent pairs, with complexities growing upwards and every tenth
// internal picture very wide (a long walk from the side).
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include "dyncomic/compose/complexity_cuts.h"
#include "dyncomic/compose/page_planner.h"
#include "dyncomic/compose/row_wrapping.h"
#include "dyncomic/compose/timebar.h"
#include "dyncomic/motion/load.h"
#include "dyncomic/tree/tree_builder.h"

namespace dyncomic {
namespace {

constexpr int kFramesPerLeaf = 24;

SnapshotTree synthetic_tree(int leaves, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  SnapshotTree tree;
  tree.frame_time = 1.0 / 120;
  for (int i = 0; i < leaves; ++i) {
    SnapshotNode leaf;
    leaf.snapshot.range = {i * kFramesPerLeaf, (i + 1) * kFramesPerLeaf - 1};
    leaf.aspect = 0.4 + 2.0 * unit(rng);
    tree.nodes.push_back(leaf);
  }
  tree.frame_count = leaves * kFramesPerLeaf;
  std::vector<int> row(leaves);
  for (int i = 0; i < leaves; ++i) row[i] = i;
  while (row.size() > 1) {
    const int p = std::uniform_int_distribution<int>(0, static_cast<int>(row.size()) - 2)(rng);
    SnapshotNode parent;
    const SnapshotNode& left = tree.nodes[row[p]];
    const SnapshotNode& right = tree.nodes[row[p + 1]];
    parent.children = {row[p], row[p + 1]};
    parent.snapshot.range = {left.snapshot.range.first, right.snapshot.range.last};
    parent.complexity =
        std::max(left.complexity.value_or(0), right.complexity.value_or(0)) + 0.01 * unit(rng);
    parent.aspect = unit(rng) < 0.1 ? 20 + 40 * unit(rng) : (left.aspect + right.aspect) * 0.8;
    const int index = static_cast<int>(tree.nodes.size());
    tree.nodes[row[p]].parent = index;
    tree.nodes[row[p + 1]].parent = index;
    tree.nodes.push_back(parent);
    row.erase(row.begin() + p + 1);
    row[p] = index;
  }
  tree.root = row[0];
  return tree;
}

const SnapshotTree& ten_minute_tree() {
  static const SnapshotTree tree = synthetic_tree(3000, 4);
  return tree;
}

// The shipped a4-storyboard's geometry: panels 40 to 120 mm high, the
// planner choosing the height that fills the pages (docs/composition.md).
PageGeometry storyboard() {
  constexpr double kMm = 72 / 25.4;
  PageGeometry g;
  g.margin_top = 12 * kMm, g.margin_right = 12 * kMm, g.margin_bottom = 11 * kMm;
  g.margin_left = 12 * kMm;
  g.panel_height = 40 * kMm, g.panel_height_max = 120 * kMm;
  g.gutter = 3.5 * kMm, g.row_gutter = 4 * kMm, g.caption_height = 7.5 * kMm;
  g.header_height = 9 * kMm, g.footer_height = 6 * kMm;
  return g;
}

void plan(benchmark::State& state, const SnapshotTree& tree, const PlanRequest& request,
          const PageGeometry& geometry = PageGeometry{}) {  // A4
  int pages = 0, panels = 0;
  for (auto _ : state) {
    const PageLayout layout = plan_pages(tree, geometry, request);
    benchmark::DoNotOptimize(layout.pages.data());
    pages = static_cast<int>(layout.pages.size());
    panels = 0;
    for (const PageLayoutPage& page : layout.pages)
      for (const RowLayout& row : page.rows) panels += static_cast<int>(row.panels.size());
  }
  state.counters["leaves"] = tree.leaf_count();
  state.counters["pages"] = pages;
  state.counters["panels"] = panels;
}

using Mode = PlanRequest::Mode;

void BM_SyntheticAllLeaves(benchmark::State& state) {
  plan(state, ten_minute_tree(), {.mode = Mode::kPanels, .panels = ten_minute_tree().leaf_count()});
}
void BM_SyntheticHalfTheLeaves(benchmark::State& state) {
  plan(state, ten_minute_tree(),
       {.mode = Mode::kPanels, .panels = ten_minute_tree().leaf_count() / 2});
}
void BM_SyntheticDefault(benchmark::State& state) { plan(state, ten_minute_tree(), {}); }
void BM_SyntheticThreshold(benchmark::State& state) {
  plan(state, ten_minute_tree(), {.mode = Mode::kThreshold, .threshold = 0.0});
}
void BM_SyntheticFit(benchmark::State& state) {
  plan(state, ten_minute_tree(), {.mode = Mode::kFit});
}
void BM_SyntheticTimebar(benchmark::State& state) {
  plan(state, ten_minute_tree(), {.mode = Mode::kTimebar, .timebar_width = 500});
}
BENCHMARK(BM_SyntheticAllLeaves)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SyntheticHalfTheLeaves)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SyntheticDefault)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SyntheticThreshold)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SyntheticFit)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SyntheticTimebar)->Unit(benchmark::kMillisecond);

std::string long_motion_path() {
  const char* path = std::getenv("DYNCOMIC_LONG_MOTION");
  return path ? path : "/tmp/long.bvh";
}

// The long motion's tree, built once (a few seconds, not timed); nullopt without the file.
const std::optional<SnapshotTree>& long_tree() {
  static const std::optional<SnapshotTree> tree = []() -> std::optional<SnapshotTree> {
    if (!std::filesystem::exists(long_motion_path())) return std::nullopt;
    const Poses poses = load_motion(long_motion_path()).poses;
    return build_snapshot_tree(poses, analyze_body(poses));
  }();
  return tree;
}

void plan_long(benchmark::State& state, PlanRequest request,
               const PageGeometry& geometry = PageGeometry{}) {
  if (!long_tree()) {
    state.SkipWithError(("no long motion at " + long_motion_path() +
                         " (see the comment at the top of compose_bench.cpp)")
                            .c_str());
    return;
  }
  if (request.mode == Mode::kPanels && request.panels == 0)
    request.panels = long_tree()->leaf_count();
  plan(state, *long_tree(), request, geometry);
  state.counters["frames"] = long_tree()->frame_count;
}

void BM_LongMotionAllLeaves(benchmark::State& state) { plan_long(state, {.mode = Mode::kPanels}); }
void BM_LongMotionDefault(benchmark::State& state) { plan_long(state, {}); }
void BM_LongMotionThreshold(benchmark::State& state) {
  plan_long(state, {.mode = Mode::kThreshold, .threshold = 0.3});
}
void BM_LongMotionFit(benchmark::State& state) { plan_long(state, {.mode = Mode::kFit}); }
void BM_LongMotionTimebar(benchmark::State& state) {
  plan_long(state, {.mode = Mode::kTimebar, .timebar_width = 500});
}
// On a storyboard whose panel height varies: the planner plans at every
// height from 40 to 120 mm (81 of them).
void BM_LongMotionAllLeavesStoryboard(benchmark::State& state) {
  plan_long(state, {.mode = Mode::kPanels}, storyboard());
}
void BM_LongMotionFitStoryboard(benchmark::State& state) {
  plan_long(state, {.mode = Mode::kFit}, storyboard());
}
BENCHMARK(BM_LongMotionAllLeaves)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LongMotionAllLeavesStoryboard)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LongMotionFitStoryboard)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LongMotionDefault)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LongMotionThreshold)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LongMotionFit)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LongMotionTimebar)->Unit(benchmark::kMillisecond);

// The parts: the §6.1 sequence (every comic from 1 panel to all leaves) and
// the row wrapping of all leaves in a free number of rows.
void BM_SyntheticCutSequence(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(expansion_order(ten_minute_tree()).data());
}
BENCHMARK(BM_SyntheticCutSequence)->Unit(benchmark::kMillisecond);

void BM_WrapRowsAnyCount(benchmark::State& state) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> width(55, 440);
  std::vector<double> widths(static_cast<std::size_t>(state.range(0)));
  for (double& w : widths) w = width(rng);
  int rows = 0;
  for (auto _ : state) {
    const RowBreaks breaks = wrap_rows_any_count(widths, 8, 523, static_cast<int>(widths.size()));
    rows = static_cast<int>(breaks.row_starts.size());
    benchmark::DoNotOptimize(breaks.cost);
  }
  state.counters["rows"] = rows;
}
BENCHMARK(BM_WrapRowsAnyCount)
    ->Arg(100)
    ->Arg(1000)
    ->Arg(3000)
    ->Arg(12000)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace dyncomic

BENCHMARK_MAIN();
