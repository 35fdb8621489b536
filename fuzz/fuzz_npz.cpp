// .npz archive (libzip) → the first (frames, joints, 3) array in it.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "dyncomic/motion/npy_reader.h"

#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path =
      dyncomic::fuzz::scratch_file(dyncomic::fuzz::as_text(data, size), ".npz");
  dyncomic::fuzz::expect_only_library_errors([&] {
    std::vector<std::string> warnings;
    (void)dyncomic::read_npz_file(path, "", &warnings);
  });
  return 0;
}
