// Parse and forward kinematics of a long real motion.
//
//   python3 bench/concat_bvh.py /tmp/cmu131x10.bvh ../shared/data/cmu-131/*.bvh --repeat
//   10 build/bench/motion/motion_bench /tmp/cmu131x10.bvh
#include <fstream>
#include <iostream>
#include <sstream>

#include <benchmark/benchmark.h>

#include "dyncomic/motion/bvh_reader.h"
#include "dyncomic/motion/forward_kinematics.h"
#include "dyncomic/motion/load.h"

namespace {

std::string g_path, g_text;

void BM_ReadBvh(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(dyncomic::read_bvh(g_text, "bench.bvh"));
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * g_text.size()));
}

void BM_ForwardKinematics(benchmark::State& state) {
  const dyncomic::Motion motion = dyncomic::read_bvh(g_text, "bench.bvh");
  for (auto _ : state) benchmark::DoNotOptimize(dyncomic::compute_world_positions(motion));
  state.counters["frames"] = motion.frame_count;
}

// The whole way in: the file read, posed and normalised (motion/load.h).
void BM_LoadMotion(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(dyncomic::load_motion(g_path));
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * g_text.size()));
}

BENCHMARK(BM_ReadBvh)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ForwardKinematics)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LoadMotion)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (argc != 2) {
    std::cerr << "usage: motion_bench [benchmark options] LONG.bvh\n";
    return 2;
  }
  g_path = argv[1];
  std::ifstream file(g_path, std::ios::binary);
  std::stringstream buffer;
  buffer << file.rdbuf();
  g_text = buffer.str();
  if (g_text.empty()) {
    std::cerr << argv[1] << ": cannot read\n";
    return 1;
  }
  benchmark::RunSpecifiedBenchmarks();
  return 0;
}
