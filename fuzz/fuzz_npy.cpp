// .npy bytes → a (frames, joints, 3) array.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "dyncomic/motion/npy_reader.h"

#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  dyncomic::fuzz::expect_only_library_errors([&] {
    std::vector<std::string> warnings;
    (void)dyncomic::read_npy(dyncomic::fuzz::as_text(data, size), "fuzz.npy", &warnings);
  });
  return 0;
}
