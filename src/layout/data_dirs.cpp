#include "dyncomic/layout/data_dirs.h"

namespace dyncomic {

namespace fs = std::filesystem;

fs::path find_data_file(const DataDirs& dirs, const fs::path& relative) {
  for (const fs::path& dir : dirs) {
    std::error_code error;
    const fs::path candidate = dir / relative;
    if (fs::is_regular_file(candidate, error)) return candidate.lexically_normal();
  }
  return {};
}

}  // namespace dyncomic
