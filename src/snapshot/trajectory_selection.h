// The two representative trajectories of a duration (§4.1).
#pragma once

#include <array>
#include <span>
#include <vector>

#include "dyncomic/common/frame_range.h"
#include "dyncomic/motion/poses.h"
#include "dyncomic/snapshot/body_model.h"

namespace dyncomic {

// Long durations are clustered on at most this many evenly spaced frames:
// Eq. 1 sums over frames, so a uniform subsample estimates it up to a
// constant factor, which k-means does not care about; 256 samples resolve
// every stroke of a 10-second duration and keep the root of a 10-minute
// motion as cheap as a leaf.
inline constexpr int kTrajectoryClusterFrames = 256;

struct TrajectoryClusters {
  // Members of each cluster: indices into the `candidates` given.
  std::array<std::vector<int>, 2> members;
  // The member of each cluster nearest its mean under Eq. 1 (index into
  // `candidates`); both equal when there is only one candidate.
  std::array<int, 2> representatives{0, 0};
};

// k-means with k = 2 over the trajectories of `candidates` (joint indices)
// during `frames` (ascending frame indices). Distance: Eq. 1, the summed
// per-frame Euclidean distance of the trajectories each centred on its own
// mean. Cluster means are weighted by `weights` (one per candidate; e.g. the
// BodyModel weights, so a hand of 15 finger joints does not outweigh an
// arm). Seeding is deterministic: the trajectory farthest from the weighted
// mean of all, then the one farthest from it; Lloyd iterations until no
// assignment changes. Ties go to the lower candidate index.
TrajectoryClusters cluster_trajectories(const Poses& poses, std::span<const int> candidates,
                                        std::span<const double> weights,
                                        std::span<const int> frames);

// The two trajectory joints of `range` (§4.1): the representatives of the
// two clusters of the body points, as joint indices, ascending.
std::array<int, 2> select_trajectory_joints(const Poses& poses, const BodyModel& body,
                                            FrameRange range);

}  // namespace dyncomic
