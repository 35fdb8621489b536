#include "support/shared_data.h"

#include <algorithm>

namespace dyncomic::testing {

std::filesystem::path shared_data_dir() {
  const std::filesystem::path dir(DYNCOMIC_SHARED_DATA);
  std::error_code error;
  if (!std::filesystem::is_directory(dir, error)) return {};
  return std::filesystem::weakly_canonical(dir, error);
}

std::vector<std::filesystem::path> shared_bvh_files(const std::string& relative) {
  std::vector<std::filesystem::path> files;
  const auto root = shared_data_dir();
  if (root.empty()) return files;
  const auto dir = relative.empty() ? root : root / relative;
  std::error_code error;
  if (!std::filesystem::exists(dir, error)) return files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir)) {
    if (entry.is_regular_file() && entry.path().extension() == ".bvh")
      files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::filesystem::path test_source_dir() { return DYNCOMIC_TEST_SOURCE_DIR; }

const std::vector<std::filesystem::path>& project_data_dirs() {
  static const std::vector<std::filesystem::path> dirs{DYNCOMIC_SOURCE_DIR};
  return dirs;
}

std::filesystem::path example_motion() {
  return std::filesystem::path(DYNCOMIC_SOURCE_DIR) / "examples/walk_and_wave.bvh";
}

}  // namespace dyncomic::testing
