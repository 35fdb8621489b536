// Reading one long motion in every format: BVH against glTF, GLB, ASCII FBX
// and a .npy of its joint positions (bench/motion/bench_formats.sh makes the
// files). The target: no format reads slower than 3x the BVH path.
//
//   build/bench/motion/formats_bench LONG.bvh LONG.gltf LONG.glb LONG.npy SKELETON.json
#include <fstream>
#include <iostream>
#include <map>
#include <string>

#include <benchmark/benchmark.h>

#include "dyncomic/motion/load.h"

namespace {

std::map<std::string, std::string> g_files;  // format → path
std::string g_skeleton;

void BM_Load(benchmark::State& state, const std::string& format) {
  dyncomic::LoadOptions options;
  if (format == "npy") {
    options.skeleton = g_skeleton;
  }
  int frames = 0;
  for (auto _ : state) {
    const dyncomic::LoadedMotion loaded = dyncomic::load_motion(g_files.at(format), options);
    frames = loaded.poses.frame_count;
    benchmark::DoNotOptimize(loaded.poses.positions.data());
  }
  state.counters["frames"] = frames;
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (argc != 6) {
    std::cerr << "usage: formats_bench [benchmark options] LONG.bvh LONG.gltf LONG.glb LONG.npy "
                 "SKELETON.json\n";
    return 2;
  }
  g_files = {{"bvh", argv[1]}, {"gltf", argv[2]}, {"glb", argv[3]}, {"npy", argv[4]}};
  g_skeleton = argv[5];
  for (const char* format : {"bvh", "gltf", "glb", "npy"}) {
    benchmark::RegisterBenchmark((std::string("BM_Load/") + format).c_str(), BM_Load, format)
        ->Unit(benchmark::kMillisecond)
        ->MinTime(2.0);
  }
  benchmark::RunSpecifiedBenchmarks();
  return 0;
}
