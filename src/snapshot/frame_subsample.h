// Evenly spaced frames of a range: how the snapshot stage keeps the cost of a
// long duration bounded (k-means of §4.1, view search of §4.3, Eq. 4).
#pragma once

#include <vector>

#include "dyncomic/common/frame_range.h"

namespace dyncomic {

// All frames of `range` when it has at most `max_count` (>= 2) of them;
// otherwise `max_count` frames spread evenly over it, first and last included,
// ascending. Integer arithmetic only, so the choice is exact and repeatable.
std::vector<int> evenly_spaced_frames(FrameRange range, int max_count);

}  // namespace dyncomic
