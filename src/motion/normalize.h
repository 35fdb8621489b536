// Up axis, body height and unit guess: turning file-space poses into the
// y-up space the method works in (docs/motion.md, "Normalisation").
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

// The contract of every stage after motion/ (snapshot/, tree/, compose/,
// document/): poses normalised (y_up, body_height > 0, both finite), a
// frame time > 0, at least one frame, and a position for every joint at
// every frame. Throws RequestError("poses") saying what is missing, so a
// caller that skipped normalisation learns it in every build, not only
// where asserts are compiled in.
void require_normalized(const Poses& poses);

// "y", "-z", ... and back; parse returns nullopt for anything else.
std::string_view to_string(UpAxis axis);
std::optional<UpAxis> parse_up_axis(std::string_view text);
std::string_view to_string(LengthUnit unit);

// The unit vector of an axis in the file's frame ("-z" → (0, 0, -1)).
Eigen::Vector3d up_vector(UpAxis axis);

}  // namespace dyncomic
