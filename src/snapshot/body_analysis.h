// What the method measures of one motion's body, once: every stage after
// motion/ shares it (segmentation, snapshots, the tree's C_pose, drawing).
#pragma once

#include "dyncomic/motion/poses.h"
#include "dyncomic/snapshot/body_model.h"
#include "dyncomic/snapshot/pose_distance.h"

namespace dyncomic {

struct BodyAnalysis {
  BodyModel body;     // make_body_model(poses)
  PoseClouds clouds;  // make_pose_clouds(poses, body): every frame, row f = frame f
};

// The analysis of `poses`, which must be normalised (require_normalized)
// and hold at least one frame; the result belongs to those poses only.
BodyAnalysis analyze_body(const Poses& poses);

}  // namespace dyncomic
