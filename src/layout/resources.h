// The shipped layouts and templates by name, or layout and template files
// by path; names are looked up in the data folders (layout/data_dirs.h).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "dyncomic/layout/comic_template.h"
#include "dyncomic/layout/data_dirs.h"
#include "dyncomic/layout/layout.h"

namespace dyncomic {

// The names of the shipped layouts ("layouts") or templates ("templates")
// in any of `dirs`, sorted.
std::vector<std::string> shipped_names(const DataDirs& dirs, std::string_view kind);

// A shipped layout by name ("a4-storyboard") or a layout file by path (any
// argument holding a '/' or ending in ".xml"). Throws InputError when
// neither exists, naming the shipped ones.
Layout load_layout(std::string_view name_or_path, const DataDirs& dirs);

// A shipped template by name ("classic") or a template file by path; its
// fonts are looked up beside it, then in the fonts/ of `dirs`.
ComicTemplate load_template(std::string_view name_or_path, const DataDirs& dirs);

// The names of both defaults.
inline constexpr std::string_view kDefaultLayout = "a4-storyboard";
inline constexpr std::string_view kDefaultTemplate = "classic";

}  // namespace dyncomic
