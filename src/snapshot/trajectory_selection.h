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

// A body point moves in a duration when its path is at least this share of
// the most-moving point's path (measured on the clustering's frames).
// A quarter: the two hands of a wave both move (the forearms too), the trunk
// swaying under them (3–10% of a hand's path) does not (docs/method.md,
// "Trajectories").
inline constexpr double kMovingFraction = 0.25;
// With several subjects, a subject takes part in the choice when its
// most-moving point moves at least this share of the most-moving point of
// all: a tenth, so a subject that only gestures beside one who walks still
// gets its trajectory.
inline constexpr double kSubjectMovingFraction = 0.1;
// A duration is still when no body point's path reaches this share of the
// body height: §4.1's clusters are then taken as they come.
inline constexpr double kStillPathFraction = 0.02;
// Two moving points are of different body parts when they are at least this
// share of the body height apart along the bones (or of different
// subjects): farther than the ends of one limb from the joint it swings
// about (a leg from the hip is about half a body height, an arm from the
// shoulder less), nearer than a hand and the head (about 0.7) or the two
// hands (0.9).
inline constexpr double kBodyPartSeparationFraction = 0.6;

// The two trajectory joints of `range` (§4.1), as joint indices, ascending.
//
// §4.1's two groups of similarly moving points, with representatives that
// move (docs/method.md, "Trajectories"). The member nearest a cluster's
// mean, as §4.1 takes it, is often one that barely moves: points that
// barely move pull the mean towards zero (a shin while both hands wave).
// So:
// - where the points that move (kMovingFraction) span two body parts
//   (kBodyPartSeparationFraction), k-means (cluster_trajectories' rule) runs
//   over those points only, and each cluster gives its member nearest its
//   mean;
// - where they are one body part (a single arm waving), the moving point
//   nearest the mean of the moving points, and the body point of another
//   part (that far from the most-moving point along the bones) that moves
//   most: the other
//   group of §4.1 is the rest of the body, and this shows how much of it
//   moves (a dot where it stays);
// - with two or more subjects that move (kSubjectMovingFraction), one
//   trajectory per subject for the two that move most: from each, of the
//   two groups of its own moving points (kMovingFraction of its own
//   most-moving point), the member nearest the mean of the group that moves
//   more. A handshake shows a hand of each;
// - a still duration (kStillPathFraction): the members nearest the
//   clusters' means, as §4.1 says.
std::array<int, 2> select_trajectory_joints(const Poses& poses, const BodyModel& body,
                                            FrameRange range);

}  // namespace dyncomic
