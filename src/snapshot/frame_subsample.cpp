#include "dyncomic/snapshot/frame_subsample.h"

#include <cassert>

#include "dyncomic/motion/frame_sampling.h"

namespace dyncomic {

std::vector<int> evenly_spaced_frames(FrameRange range, int max_count) {
  assert(max_count >= 2 && range.first <= range.last);
  // The motion stage's spacing, shifted to the range's first frame.
  std::vector<int> frames = sample_frames(range.size(), max_count);
  for (int& f : frames) f += range.first;
  return frames;
}

}  // namespace dyncomic
