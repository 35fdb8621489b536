#include "dyncomic/layout/resources.h"

#include <algorithm>
#include <set>

#include "dyncomic/common/error.h"
#include "dyncomic/common/str_cat.h"

namespace dyncomic {
namespace {

namespace fs = std::filesystem;

bool names_a_file(std::string_view argument) {
  return argument.find('/') != std::string_view::npos || argument.ends_with(".xml");
}

fs::path find_named(const DataDirs& dirs, std::string_view kind, std::string_view name) {
  return find_data_file(dirs, fs::path(kind) / str_cat(name, ".xml"));
}

[[noreturn]] void no_such(const DataDirs& dirs, std::string_view kind, std::string_view singular,
                          std::string_view name) {
  std::string shipped;
  for (const std::string& n : shipped_names(dirs, kind))
    shipped += str_cat(shipped.empty() ? "" : ", ", n);
  throw InputError({std::string(name), 0, 0},
                   str_cat("no such ", singular,
                           " (shipped: ", shipped.empty() ? std::string("none found") : shipped,
                           "; or give the path of an XML file)"));
}

}  // namespace

std::vector<std::string> shipped_names(const DataDirs& dirs, std::string_view kind) {
  std::set<std::string> names;
  for (const fs::path& dir : dirs) {
    std::error_code error;
    for (fs::directory_iterator it(dir / kind, error), end; !error && it != end;
         it.increment(error)) {
      if (it->path().extension() == ".xml") names.insert(it->path().stem().string());
    }
  }
  return {names.begin(), names.end()};
}

Layout load_layout(std::string_view name_or_path, const DataDirs& dirs) {
  if (names_a_file(name_or_path)) return read_layout_file(std::string(name_or_path));
  const fs::path file = find_named(dirs, "layouts", name_or_path);
  if (file.empty()) no_such(dirs, "layouts", "layout", name_or_path);
  return read_layout_file(file.string());
}

ComicTemplate load_template(std::string_view name_or_path, const DataDirs& dirs) {
  if (names_a_file(name_or_path)) return read_template_file(std::string(name_or_path), dirs);
  const fs::path file = find_named(dirs, "templates", name_or_path);
  if (file.empty()) no_such(dirs, "templates", "template", name_or_path);
  return read_template_file(file.string(), dirs);
}

}  // namespace dyncomic
