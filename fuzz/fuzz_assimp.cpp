// FBX, glTF 2.0 (.gltf, .glb) and Collada through the Assimp import
// wrapper, with its limits: the first byte picks the format, the import may
// open 4 MB in all and stops after 2 s (Assimp itself is fuzzed upstream;
// this target exercises our wrapper: the skeleton choice, the sampling,
// the limits).
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "dyncomic/motion/assimp_reader.h"

#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  using dyncomic::MotionFormat;
  static constexpr MotionFormat kFormats[] = {MotionFormat::kGltf, MotionFormat::kGltf,
                                              MotionFormat::kFbx, MotionFormat::kCollada};
  static constexpr const char* kExtensions[] = {".gltf", ".glb", ".fbx", ".dae"};
  const int pick = data[0] % 4;
  const std::string path =
      dyncomic::fuzz::scratch_file(dyncomic::fuzz::as_text(data + 1, size - 1), kExtensions[pick]);
  dyncomic::fuzz::expect_only_library_errors([&] {
    dyncomic::SceneReadOptions options;
    options.format = kFormats[pick];
    options.max_file_bytes = std::size_t{4} << 20;
    options.time_limit = std::chrono::milliseconds(2000);
    std::vector<std::string> warnings;
    (void)dyncomic::read_scene_file(path, options, &warnings);
  });
  return 0;
}
