#include "support/motion_files.h"

#include <atomic>
#include <fstream>
#include <stdexcept>
#include <unistd.h>

namespace dyncomic::testing {

Poses load_poses(const std::filesystem::path& path, const LoadOptions& options) {
  return load_motion(path.string(), options).poses;
}

Poses load_poses_from_text(const std::string& text, const std::string& name,
                           const LoadOptions& options) {
  static std::atomic<int> counter{0};
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() /
      ("dyncomic-motion-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / name;
  {
    std::ofstream out(file, std::ios::binary);
    out << text;
    if (!out) throw std::runtime_error("cannot write the test motion " + file.string());
  }
  // The folder goes whether the motion reads or not.
  struct Remove {
    std::filesystem::path dir;
    ~Remove() {
      std::error_code ignored;
      std::filesystem::remove_all(dir, ignored);
    }
  } remove{dir};
  return load_poses(file, options);
}

}  // namespace dyncomic::testing
