// BVH text → Motion, and forward kinematics of what it reads (the angles
// and offsets of a hostile file reach the matrix code).
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "dyncomic/motion/bvh_reader.h"
#include "dyncomic/motion/forward_kinematics.h"

#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  dyncomic::fuzz::expect_only_library_errors([&] {
    std::vector<std::string> warnings;
    const dyncomic::Motion motion =
        dyncomic::read_bvh(dyncomic::fuzz::as_text(data, size), "fuzz.bvh", &warnings);
    if (motion.frame_count > 0) (void)dyncomic::compute_world_positions(motion);
  });
  return 0;
}
