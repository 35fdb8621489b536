// Poses from stored joint positions (NumPy arrays, poses JSON): for formats
// that hold world positions, what forward kinematics is for BVH.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "dyncomic/motion/poses.h"

namespace dyncomic {

// File-space Poses of `frames` frames of the joints named `names`, linked by
// `parents` (one per joint, -1 for roots, any order, no cycles: see
// check_parents in skeleton_presets.h). `xyz` holds frames × joints × 3
// values in the given joint order; `end_sites` marks end sites (empty: none).
// The joints are put depth first from each root (parents before children, as
// Poses requires), a subject per root; bones are marked (mark_bones).
Poses poses_from_positions(const std::string& source, const std::vector<std::string>& names,
                           const std::vector<int>& parents,
                           const std::vector<std::uint8_t>& end_sites, std::size_t frames,
                           std::span<const double> xyz, double frame_time);

}  // namespace dyncomic
