// Limits on what one motion may hold, whatever its format (docs/limits.md).
#pragma once

namespace dyncomic {

// Joints of one motion, end sites and every subject included. A full-body
// capture has 20-60 (CMU's 31, a Vicon skeleton with fingers about 60), a
// game rig with a face a few hundred; a stick figure of more than this is
// no longer readable in a panel, and the snapshot analysis (§4) costs time
// in proportion to joints × frames, so a file over the limit is refused as
// soon as it is read, not after minutes of work on it.
inline constexpr int kMaxJoints = 1024;

}  // namespace dyncomic
