// Forward kinematics: local channels → world positions of every joint and end site.
#pragma once

#include "motion/motion.h"
#include "motion/poses.h"

namespace dyncomic {

// World positions in the file's own axes and units ("file" space). Rotations
// compose in the order the channels are listed (intrinsic), as three.js,
// Blender and bvh11 do; position channels replace the joint's OFFSET.
// Also fills Poses::is_bone (links whose length stays constant).
Poses compute_world_positions(const Motion& motion);

}  // namespace dyncomic
