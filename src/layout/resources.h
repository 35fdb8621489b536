// Where the shipped layouts, templates and fonts are found.
//
// They live in the source tree (layouts/, templates/, fonts/), which a build
// knows as DYNCOMIC_SOURCE_DIR, so a fresh build directory of a clean clone
// finds them; $DYNCOMIC_DATA_DIR, when set, is searched first (an installed
// copy, or a studio's own collection).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "dyncomic/layout/comic_template.h"
#include "dyncomic/layout/layout.h"

namespace dyncomic {

// The folders searched, in order: $DYNCOMIC_DATA_DIR (if set), the source tree.
std::vector<std::filesystem::path> data_dirs();

// `relative` (such as "fonts/dejavu/DejaVuSans.ttf") in the first data
// folder holding it; empty when none does.
std::filesystem::path find_data_file(const std::filesystem::path& relative);

// The names of the shipped layouts ("layouts") or templates ("templates"), sorted.
std::vector<std::string> shipped_names(std::string_view kind);

// A shipped layout by name ("a4-storyboard") or a layout file by path (any
// argument holding a '/' or ending in ".xml"). Throws InputError when
// neither exists, naming the shipped ones.
Layout load_layout(std::string_view name_or_path);

// A shipped template by name ("classic") or a template file by path.
ComicTemplate load_template(std::string_view name_or_path);

// The names of both defaults.
inline constexpr std::string_view kDefaultLayout = "a4-storyboard";
inline constexpr std::string_view kDefaultTemplate = "classic";

}  // namespace dyncomic
