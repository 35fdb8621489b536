// Poses JSON (what `dyncomic poses --format json` writes) → Poses.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "dyncomic/motion/poses_json_reader.h"

#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path =
      dyncomic::fuzz::scratch_file(dyncomic::fuzz::as_text(data, size), ".json");
  dyncomic::fuzz::expect_only_library_errors([&] {
    std::vector<std::string> warnings;
    (void)dyncomic::read_poses_json_file(path, std::nullopt, &warnings);
  });
  return 0;
}
