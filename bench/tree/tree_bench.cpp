// Google Benchmark of the tree stage on real data (../shared/data):
// C_pose exact and sampled, one snapshot, whole trees. The 10-minute motion
// of the speed targets is timed by time_tree.sh on the real command.
#include <filesystem>
#include <map>
#include <string>

#include <benchmark/benchmark.h>

#include "dyncomic/motion/load.h"
#include "dyncomic/snapshot/body_model.h"
#include "dyncomic/snapshot/segmentation.h"
#include "dyncomic/snapshot/snapshot_builder.h"
#include "dyncomic/tree/combining_complexity.h"
#include "dyncomic/tree/tree_builder.h"

namespace dyncomic {
namespace {

const Poses& motion(const std::string& name) {
  static std::map<std::string, Poses> cache;
  auto it = cache.find(name);
  if (it == cache.end()) {
    const auto path = std::filesystem::path(DYNCOMIC_SHARED_DATA) / name;
    it = cache.emplace(name, load_motion(path.string()).poses).first;
  }
  return it->second;
}

// Two halves of cmu-131/131_03 (500 and 602 frames at 120 fps).
void BM_PoseComplexity(benchmark::State& state, PoseComplexityMethod method) {
  const Poses& poses = motion("cmu-131/131_03.bvh");
  const BodyModel body = make_body_model(poses);
  const PoseClouds clouds = make_pose_clouds(poses, body);
  for (auto _ : state)
    benchmark::DoNotOptimize(pose_complexity(clouds, {0, 499}, {500, 1101}, method));
}
BENCHMARK_CAPTURE(BM_PoseComplexity, exact, PoseComplexityMethod::kExact)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PoseComplexity, sampled, PoseComplexityMethod::kSampled)
    ->Unit(benchmark::kMillisecond);

// One snapshot of a leaf-sized duration (0.5 s) and of the whole motion.
void BM_MakeSnapshot(benchmark::State& state) {
  const Poses& poses = motion("cmu-131/131_03.bvh");
  const BodyAnalysis analysis = analyze_body(poses);
  std::vector<int> pool{0};
  for (const FrameRange& s : segment_monotonic(poses, analysis.body)) pool.push_back(s.last);
  const SnapshotContext context(analysis, pool);
  const FrameRange range{0, static_cast<int>(state.range(0)) - 1};
  for (auto _ : state) benchmark::DoNotOptimize(make_snapshot(poses, range, context));
}
BENCHMARK(BM_MakeSnapshot)->Arg(60)->Arg(1102)->Unit(benchmark::kMicrosecond);

void BM_BuildTree(benchmark::State& state, const char* name) {
  const Poses& poses = motion(name);
  for (auto _ : state) benchmark::DoNotOptimize(build_snapshot_tree(poses, analyze_body(poses)));
  state.counters["frames"] = poses.frame_count;
}
BENCHMARK_CAPTURE(BM_BuildTree, cmu_131_02, "cmu-131/131_02.bvh")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_BuildTree, cmu_cc_005_02, "cmu-cc/005_02.bvh")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_BuildTree, bandai_dance_short,
                  "bandai-1/data/dataset-1_dance-short_normal_001.bvh")
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace dyncomic

BENCHMARK_MAIN();
