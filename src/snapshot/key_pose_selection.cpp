#include "dyncomic/snapshot/key_pose_selection.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace dyncomic {

std::vector<int> select_key_frames(const PoseClouds& clouds, FrameRange range,
                                   std::span<const int> pool) {
  assert(range.last < clouds.size());
  const auto begin = std::lower_bound(pool.begin(), pool.end(), range.first);
  const auto end = std::upper_bound(pool.begin(), pool.end(), range.last);
  std::vector<int> candidates(begin, end);
  if (candidates.empty()) return {range.last};
  if (candidates.size() == 1) return candidates;

  const int count = static_cast<int>(candidates.size());
  std::vector<double> nearest(static_cast<std::size_t>(count),
                              std::numeric_limits<double>::infinity());
  std::vector<std::uint8_t> chosen(static_cast<std::size_t>(count), 0);
  std::vector<int> keys;
  int next = count - 1;  // the range's last pool frame
  // Squared distances are in squared body heights (pose_distance.h).
  const double min_squared = kKeyPoseMinDistanceFraction * kKeyPoseMinDistanceFraction;
  while (true) {
    chosen[next] = 1;
    keys.push_back(candidates[next]);
    if (static_cast<int>(keys.size()) >= kMaxKeyPoses) break;
    int best = -1;
    double best_squared = -1;
    for (int i = 0; i < count; ++i) {
      if (chosen[i]) continue;
      nearest[i] = std::min(
          nearest[i], aligned_squared_distance(clouds, candidates[i], clouds, candidates[next]));
      if (nearest[i] > best_squared) best_squared = nearest[i], best = i;
    }
    if (best < 0 || best_squared < min_squared) break;
    next = best;
  }
  std::sort(keys.begin(), keys.end());
  return keys;
}

}  // namespace dyncomic
