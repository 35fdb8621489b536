// Forward kinematics: local channels → world positions of every joint and end site.
#pragma once

#include <span>

#include "dyncomic/motion/motion.h"
#include "dyncomic/motion/poses.h"

namespace dyncomic {

// World positions of every joint and end site for every frame, in the file's
// own axes and units ("file" space). Rotations compose in the order the
// channels are listed (intrinsic), as three.js, Blender and bvh11 do;
// position channels replace the OFFSET components they name. Also marks
// Poses::is_bone: links whose length stays constant and is not zero.
// Throws InputError when the poses would be absurdly large.
Poses compute_world_positions(const Motion& motion);

// The same for only `frames` (valid indices, in the order given):
// Poses::frame_count is frames.size(). For quick looks such as `info`.
Poses compute_world_positions(const Motion& motion, std::span<const int> frames);

}  // namespace dyncomic
