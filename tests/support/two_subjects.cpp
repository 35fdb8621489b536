#include "support/two_subjects.h"

#include <cstdio>
#include <cstdlib>
#include <unistd.h>

#include "support/shared_data.h"

namespace dyncomic::testing {
namespace {

// This process's folder of joined files, removed when the process ends.
struct JoinedFolder {
  std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("dyncomic-joined-" + std::to_string(::getpid()));
  ~JoinedFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path, ignored);
  }
};

const std::filesystem::path& joined_folder() {
  static const JoinedFolder folder;
  return folder.path;
}

}  // namespace

std::filesystem::path joined_subjects(const std::filesystem::path& a,
                                      const std::filesystem::path& b, double shift) {
  const std::filesystem::path data = shared_data_dir();
  if (data.empty()) return {};
  const std::filesystem::path tool =
      std::filesystem::path(DYNCOMIC_SOURCE_DIR) / "bench" / "join_subjects.py";
  if (!std::filesystem::exists(tool)) return {};
  char shift_text[32];
  std::snprintf(shift_text, sizeof shift_text, "%g", shift);
  const std::filesystem::path& dir = joined_folder();
  std::filesystem::create_directories(dir);
  const std::filesystem::path out =
      dir / (a.stem().string() + "+" + b.stem().string() + "@" + shift_text + ".bvh");
  if (std::filesystem::exists(out)) return out;
  const std::filesystem::path partial = out.string() + ".part";
  const std::string command = "python3 '" + tool.string() + "' '" + a.string() + "' '" +
                              b.string() + "' '" + partial.string() + "' --shift-x " + shift_text +
                              " > /dev/null 2>&1";
  if (std::system(command.c_str()) != 0) return {};
  std::filesystem::rename(partial, out);
  return out;
}

}  // namespace dyncomic::testing
