#include "snapshot/frame_subsample.h"

#include <cassert>
#include <cstdint>

namespace dyncomic {

std::vector<int> evenly_spaced_frames(FrameRange range, int max_count) {
  assert(max_count >= 2 && range.first <= range.last);
  const int size = range.size();
  std::vector<int> frames;
  if (size <= max_count) {
    frames.reserve(static_cast<std::size_t>(size));
    for (int f = range.first; f <= range.last; ++f) frames.push_back(f);
    return frames;
  }
  frames.reserve(static_cast<std::size_t>(max_count));
  const std::int64_t span = size - 1, steps = max_count - 1;
  for (std::int64_t i = 0; i < max_count; ++i)
    frames.push_back(range.first + static_cast<int>((i * span + steps / 2) / steps));
  return frames;
}

}  // namespace dyncomic
