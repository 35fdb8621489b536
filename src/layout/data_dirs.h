// The folders the shipped layouts, templates and fonts are looked up in.
//
// Each folder holds layouts/, templates/ and fonts/ (an installed
// share/dyncomic, the source tree of a build, a studio's own collection).
// The library reads no environment and knows no install prefix: the caller
// says where to look (the command line: $DYNCOMIC_DATA_DIR, then
// ../share/dyncomic beside the executable, then the source tree it was
// built from).
#pragma once

#include <filesystem>
#include <vector>

namespace dyncomic {

// Searched in order; the first folder holding a file wins.
using DataDirs = std::vector<std::filesystem::path>;

// `relative` (such as "fonts/dejavu/DejaVuSans.ttf") in the first of `dirs`
// holding it as a regular file; empty when none does.
std::filesystem::path find_data_file(const DataDirs& dirs, const std::filesystem::path& relative);

}  // namespace dyncomic
