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

// Marks Poses::is_bone and Poses::is_helper_link from the positions, judged
// on evenly spaced frames (frame_sampling.h): a link is a bone when its
// length stays within 0.1% of its mean and is not a point (shorter than
// 1/1000 of the median link). compute_world_positions calls it; readers of
// formats that store positions call it themselves.
void mark_bones(Poses& poses);

// The same for only `frames` (valid indices, in the order given):
// Poses::frame_count is frames.size(). For quick looks such as `info`.
Poses compute_world_positions(const Motion& motion, std::span<const int> frames);

}  // namespace dyncomic
