// Up axis, body height and unit guess: turning file-space poses into the
// y-up space the method works in (DESIGN §3.1).
#pragma once

#include <optional>
#include <string_view>

#include "dyncomic/motion/poses.h"

namespace dyncomic {

// The file's up axis, judged from the animated body (head above feet over
// the frames), not from the rest pose.
UpAxis detect_up_axis(const Poses& file_space);

// Rotates file-space poses so that `up` becomes +y (right-handed, lengths
// unchanged), measures body height (always > 0) and guesses the unit. `up`
// defaults to detect_up_axis(). Result has y_up = true.
Poses normalize_poses(Poses file_space, std::optional<UpAxis> up = std::nullopt);

// "y", "-z", ... and back; parse returns nullopt for anything else.
std::string_view to_string(UpAxis axis);
std::optional<UpAxis> parse_up_axis(std::string_view text);
std::string_view to_string(LengthUnit unit);

// The unit vector of an axis in the file's frame ("-z" → (0, 0, -1)).
Eigen::Vector3d up_vector(UpAxis axis);

}  // namespace dyncomic
