// One snapshot: what the paper stores per tree node (§5.2, last paragraph).
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>

#include "dyncomic/common/frame_range.h"

namespace dyncomic {

struct Snapshot {
  FrameRange range;
  // Unit vector from the scene centre towards the eye (the paper's n, §4.3),
  // in y-up world space; the camera is orthographic with up = world up.
  Eigen::Vector3d view_direction = Eigen::Vector3d::UnitZ();
  // Unit vector perpendicular to view_direction that points up on the screen:
  // world up projected into the picture plane; for a view from straight above
  // the motion's stable choice (view_selection.h, screen_up_for); make_scene
  // uses it.
  Eigen::Vector3d screen_up = Eigen::Vector3d::UnitY();
  std::array<int, 2> trajectory_joints{0, 0};  // joint indices into Poses (§4.1)
  std::vector<int> key_frames;                 // ascending, inside range, from the pool (§4.2)
};

}  // namespace dyncomic
