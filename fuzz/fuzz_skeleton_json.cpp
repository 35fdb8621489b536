// Skeleton JSON (the joints of .npy/.npz arrays) → ArraySkeleton.
#include <cstddef>
#include <cstdint>
#include <string>

#include "dyncomic/motion/skeleton_presets.h"

#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path =
      dyncomic::fuzz::scratch_file(dyncomic::fuzz::as_text(data, size), ".json");
  dyncomic::fuzz::expect_only_library_errors([&] { (void)dyncomic::read_skeleton_file(path); });
  return 0;
}
