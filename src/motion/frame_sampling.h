// Evenly spaced frames for analyses that need not see every frame.
#pragma once

#include <vector>

namespace dyncomic {

// Up axis, body height and bone rigidity are judged on at most this many
// frames, evenly spaced: enough to see every action of a long capture, and
// the same frames whether all frames or only these were posed (so `info`,
// which poses only these, agrees with `tree`, which poses all).
inline constexpr int kAnalysisFrames = 2048;

// min(frame_count, max_count) frame indices spread evenly over
// [0, frame_count), the first and last frame included; ascending, unique.
std::vector<int> sample_frames(int frame_count, int max_count);

}  // namespace dyncomic
