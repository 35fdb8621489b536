// Drawing one snapshot of a duration (§4): trajectories, key poses, view.
#pragma once

#include <span>

#include "motion/poses.h"
#include "snapshot/frame_range.h"
#include "snapshot/scene2d.h"
#include "snapshot/snapshot.h"

namespace dyncomic {

// What every snapshot of one motion shares (§4.2, §4.3).
struct SnapshotContext {
  std::span<const int> key_frame_pool;  // ascending candidate key frames (§4.2)
  // The whole motion's unconstrained view direction n*_entire; every
  // snapshot searches only directions within 90° of it (§4.3).
  Eigen::Vector3d entire_view = Eigen::Vector3d::UnitZ();
};

// The snapshot of `range` (§4.1–4.3). `poses` normalised; `range` inside it.
Snapshot make_snapshot(const Poses& poses, FrameRange range, const SnapshotContext& context);

// The projected picture of a snapshot: what the renderer draws.
Scene2D make_scene(const Poses& poses, const Snapshot& snapshot);

}  // namespace dyncomic
