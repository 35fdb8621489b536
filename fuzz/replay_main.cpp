// fuzz_replay TARGET FILE|FOLDER...: runs each file through the named fuzz
// target's entry point, without libFuzzer, so that the ordinary build (and
// the sanitizer build) replays the corpora: every input a fuzz campaign
// found a bug with stays in fuzz/corpus/ as a regression test.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <string_view>
#include <vector>

#define DYNCOMIC_FUZZ_TARGET(name) \
  extern "C" int fuzz_##name##_one_input(const std::uint8_t* data, std::size_t size);
#include "fuzz_targets.inc"
#undef DYNCOMIC_FUZZ_TARGET

namespace {

using OneInput = int (*)(const std::uint8_t*, std::size_t);

struct Target {
  std::string_view name;
  OneInput run;
};

constexpr Target kTargets[] = {
#define DYNCOMIC_FUZZ_TARGET(name) {#name, fuzz_##name##_one_input},
#include "fuzz_targets.inc"
#undef DYNCOMIC_FUZZ_TARGET
};

int replay(OneInput run, const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    std::fprintf(stderr, "fuzz_replay: cannot read %s\n", file.c_str());
    return 1;
  }
  const std::string bytes{std::istreambuf_iterator<char>(in), {}};
  run(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: fuzz_replay TARGET FILE|FOLDER...\n");
    return 2;
  }
  OneInput run = nullptr;
  for (const Target& target : kTargets)
    if (target.name == argv[1]) run = target.run;
  if (run == nullptr) {
    std::fprintf(stderr, "fuzz_replay: no target %s\n", argv[1]);
    return 2;
  }
  int failures = 0, count = 0;
  for (int i = 2; i < argc; ++i) {
    const std::filesystem::path path = argv[i];
    std::vector<std::filesystem::path> files;
    if (std::filesystem::is_directory(path)) {
      for (const auto& entry : std::filesystem::directory_iterator(path))
        if (entry.is_regular_file()) files.push_back(entry.path());
    } else {
      files.push_back(path);
    }
    std::sort(files.begin(), files.end());
    for (const auto& file : files) {
      failures += replay(run, file);
      ++count;
    }
  }
  std::printf("fuzz_replay %s: %d inputs, none crashed\n", argv[1], count);
  return failures == 0 ? 0 : 1;
}
