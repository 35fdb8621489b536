#include "dyncomic/motion/frame_sampling.h"

#include <cstdint>

namespace dyncomic {

std::vector<int> sample_frames(int frame_count, int max_count) {
  std::vector<int> frames;
  if (frame_count <= 0 || max_count <= 0) return frames;
  if (frame_count <= max_count || max_count == 1) {
    const int count = frame_count <= max_count ? frame_count : 1;
    for (int f = 0; f < count; ++f) frames.push_back(f);
    return frames;
  }
  // Integer arithmetic: the same frames on every machine.
  const std::int64_t last = frame_count - 1, steps = max_count - 1;
  for (std::int64_t i = 0; i <= steps; ++i)
    frames.push_back(static_cast<int>((i * last + steps / 2) / steps));
  return frames;
}

}  // namespace dyncomic
