// Option values with units, checked as usage (exit code 2) rather than input.
#pragma once

#include <string>

#include "dyncomic/document/floor_map.h"
#include "dyncomic/page/length.h"

namespace dyncomic::cli {

// `text` as a length in points ("180mm", "11in", "612pt"); throws UsageError
// naming `option` and saying what a length looks like.
double length_option(const std::string& option, const std::string& text);

// `text` as a page size ("210mmx297mm", "A4-landscape"); throws UsageError.
PageSize page_size_option(const std::string& option, const std::string& text);

// `--floor-map` as its mode: "on", "off" or "auto" (CLI11 checks the set).
FloorMapMode floor_map_mode(const std::string& text);

}  // namespace dyncomic::cli
