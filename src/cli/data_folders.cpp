#include "dyncomic/cli/data_folders.h"

#include <charconv>
#include <cstdlib>
#include <string_view>
#include <system_error>

namespace dyncomic::cli {
namespace {

namespace fs = std::filesystem;

// An installed tree: the data folder relative to the binary's
// (../share/dyncomic for bin/dyncomic and share/dyncomic/ under one prefix).
constexpr std::string_view kInstalledData = DYNCOMIC_INSTALLED_DATA;

// The folder of the running executable (Linux: /proc/self/exe), empty when
// it cannot be told.
fs::path executable_dir() {
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  return error ? fs::path() : exe.parent_path();
}

}  // namespace

const DataDirs& data_dirs() {
  static const DataDirs dirs = [] {
    DataDirs found;
    if (const char* env = std::getenv("DYNCOMIC_DATA_DIR"); env != nullptr && *env != '\0')
      found.emplace_back(env);
    const fs::path exe = executable_dir();
    if (!exe.empty()) found.push_back((exe / kInstalledData).lexically_normal());
    // The source tree only for the binary in its own build tree: a copied
    // or installed one must not depend on a clone that may be gone.
    std::error_code error;
    if (!exe.empty() && fs::equivalent(exe, DYNCOMIC_BUILD_DIR, error))
      found.emplace_back(DYNCOMIC_SOURCE_DIR);
    return found;
  }();
  return dirs;
}

std::optional<std::int64_t> source_date_epoch() {
  const char* epoch = std::getenv("SOURCE_DATE_EPOCH");
  if (epoch == nullptr || *epoch == '\0') return std::nullopt;
  std::int64_t seconds = 0;
  const std::string_view text(epoch);
  const auto [stop, error] = std::from_chars(text.data(), text.data() + text.size(), seconds);
  if (error != std::errc() || stop != text.data() + text.size() || seconds < 0) return std::nullopt;
  return seconds;
}

}  // namespace dyncomic::cli
