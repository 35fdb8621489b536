// The key poses of a duration (§4.2).
#pragma once

#include <span>
#include <vector>

#include "dyncomic/common/frame_range.h"
#include "dyncomic/snapshot/pose_distance.h"

namespace dyncomic {

// Few poses (§4.2: the trajectories already show the continuity, finer key
// poses are one level down the tree): at most this many per snapshot.
inline constexpr int kMaxKeyPoses = 4;
// A further pose is shown only if its aligned distance (pose_distance.h, RMS
// over the body) to every pose already chosen is at least this fraction of
// the body height. Calibrated on bandai-1 (docs/method.md): neighbouring pool
// poses (a walk's left and right stride) are a median 13% apart and both
// shown; every second pool pose of a walk (the same stride a step later) is
// 1–3% away and shown once.
inline constexpr double kKeyPoseMinDistanceFraction = 0.08;

// Key frames of `range`, ascending, at least one, all from `pool` (ascending
// candidate frames: the last frames of the leaf segments and frame 0).
//
// Assa et al. 2005 keep the poses that differ most from their neighbours; we
// reach the same aim (docs/method.md, "Key poses") by farthest-point selection in
// pose-distance space over the pool frames inside the range: start from the
// range's last pool frame (the pose the duration ends in, which every
// ancestor's range also contains, so the same instant recurs the same way up
// the tree), then repeatedly add the candidate farthest from all chosen ones
// (earlier frame on ties) while it is at least kKeyPoseMinDistanceFraction of
// the body height away and
// fewer than kMaxKeyPoses are chosen. Should the range hold no pool frame
// (not the case for tree nodes), its last frame stands in.
//
// `clouds` are the pose clouds of every frame of the motion (row f = frame
// f; BodyAnalysis::clouds), `range` inside them.
std::vector<int> select_key_frames(const PoseClouds& clouds, FrameRange range,
                                   std::span<const int> pool);

}  // namespace dyncomic
