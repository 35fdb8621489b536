// Leaf segments: cutting a motion into short monotonic motions (§5.1).
#pragma once

#include <vector>

#include "motion/poses.h"
#include "snapshot/frame_range.h"

namespace dyncomic {

// Consecutive ranges tiling frames [0, poses.frame_count): cut where the total
// joint speed, lightly smoothed, has a local minimum, subject to a minimum
// segment duration. `poses` must be normalised (y-up, body_height > 0).
std::vector<FrameRange> segment_monotonic(const Poses& poses);

}  // namespace dyncomic
