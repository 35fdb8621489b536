// Writes the joint positions of a motion as a (frames, joints, 3) float32
// .npy and its skeleton as JSON, for bench_formats.sh.
//
//   build/bench/motion/make_npy MOTION.bvh OUT.npy OUT.skeleton.json
#include <fstream>
#include <iostream>

#include <nlohmann/json.hpp>
#include <xtensor/xarray.hpp>
#include <xtensor/xnpy.hpp>

#include "dyncomic/motion/load.h"

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: make_npy MOTION OUT.npy OUT.skeleton.json\n";
    return 2;
  }
  dyncomic::LoadOptions options;
  options.space = dyncomic::PoseSpace::kFile;
  const dyncomic::Poses poses = dyncomic::load_motion(argv[1], options).poses;
  const auto frames = static_cast<std::size_t>(poses.frame_count);
  const auto joints = static_cast<std::size_t>(poses.joint_count());
  xt::xarray<float> array = xt::zeros<float>({frames, joints, std::size_t{3}});
  for (std::size_t f = 0; f < frames; ++f)
    for (std::size_t j = 0; j < joints; ++j)
      for (std::size_t a = 0; a < 3; ++a)
        array(f, j, a) = static_cast<float>(
            poses.at(static_cast<int>(f), static_cast<int>(j))[static_cast<Eigen::Index>(a)]);
  xt::dump_npy(argv[2], array);
  nlohmann::json skeleton;
  skeleton["joints"] = poses.joint_names;
  skeleton["parents"] = poses.parents;
  skeleton["fps"] = 1.0 / poses.frame_time;
  std::ofstream(argv[3]) << skeleton.dump() << "\n";
  std::cout << argv[2] << ": " << frames << " frames of " << joints << " joints\n";
  return 0;
}
