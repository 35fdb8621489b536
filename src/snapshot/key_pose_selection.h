// The key poses of a duration (§4.2).
#pragma once

#include <span>
#include <vector>

#include "motion/poses.h"
#include "snapshot/body_model.h"
#include "snapshot/frame_range.h"
#include "snapshot/pose_distance.h"

namespace dyncomic {

// Few poses (§4.2: the trajectories already show the continuity, finer key
// poses are one level down the tree): at most this many per snapshot.
inline constexpr int kMaxKeyPoses = 4;
// A further pose is shown only if it differs from every pose already chosen
// by at least this much (pose distance units, hundredths of body height RMS).
// Calibrated on bandai-1 and cmu-131 (docs/method.md): the two halves of a
// walking cycle (left foot forward, right foot forward) are 10–20 units apart
// and both shown; poses of one gait phase in successive steps are 2–5 apart
// and shown once.
inline constexpr double kKeyPoseMinDistance = 8.0;

// Key frames of `range`, ascending, at least one, all from `pool` (ascending
// candidate frames: the last frames of the leaf segments and frame 0).
//
// Assa et al. 2005 keep the poses that differ most from their neighbours; we
// reach the same aim, as DESIGN §3.3 suggests, by farthest-point selection in
// pose-distance space over the pool frames inside the range: start from the
// range's last pool frame (the pose the duration ends in, which every
// ancestor's range also contains, so the same instant recurs the same way up
// the tree), then repeatedly add the candidate farthest from all chosen ones
// (earlier frame on ties) while it is at least kKeyPoseMinDistance away and
// fewer than kMaxKeyPoses are chosen. Should the range hold no pool frame
// (not the case for tree nodes), its last frame stands in.
//
// `clouds`, if given, holds every frame of `poses` (row f = frame f) and
// spares recomputing them.
std::vector<int> select_key_frames(const Poses& poses, const BodyModel& body, FrameRange range,
                                   std::span<const int> pool, const PoseClouds* clouds = nullptr);

}  // namespace dyncomic
