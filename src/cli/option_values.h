// Option values with units, checked as usage (exit code 2) rather than input.
#pragma once

#include <string>
#include <vector>

#include "dyncomic/common/frame_range.h"
#include "dyncomic/document/floor_map.h"
#include "dyncomic/page/length.h"

namespace dyncomic::cli {

// `text` as a length in points ("180mm", "11in", "612pt"); throws UsageError
// naming `option` and saying what a length looks like.
double length_option(const std::string& option, const std::string& text);

// `text` as a page size ("210mmx297mm", "A4-landscape"); throws UsageError.
PageSize page_size_option(const std::string& option, const std::string& text);

// `--cut SPEC|@FILE` as frame ranges (parse_cut_ranges): the text itself, or
// the file after '@' (at most kMaxCutFileBytes; its mistakes are bad input
// at their line). Whether they are nodes of the tree is the planner's check.
std::vector<FrameRange> cut_option(const std::string& text);

// A plan file holds one range per panel, some 12 bytes each: a megabyte is
// tens of thousands of panels, more than any tree of a long capture has leaves.
inline constexpr std::size_t kMaxCutFileBytes = 1 << 20;

// `--floor-map` as its mode: "on", "off" or "auto" (CLI11 checks the set).
FloorMapMode floor_map_mode(const std::string& text);

}  // namespace dyncomic::cli
