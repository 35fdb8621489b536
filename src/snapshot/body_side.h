// Which side of the body a joint or bone is on, as its rig names it.
#pragma once

#include <cstdint>
#include <string_view>

namespace dyncomic {

// Centre: the trunk, neck and head (and anything a rig does not name).
enum class BodySide : std::uint8_t { kCentre, kLeft, kRight };

// The side a joint's own name gives, kCentre when it names none. The name is
// split into words at non-letters and at case changes ("Shoulder_L",
// "CC_Base_L_Thigh", "LHipJoint", "LeftArm", "Bip01 R Foot", "mixamorig:LeftHand");
// a word "l" or one starting with "left" is left, "r" or "right…" right.
// Names that say nothing ("lhand", "Hips") are kCentre here; body_model.h
// lets such joints inherit their parent's side.
BodySide side_from_name(std::string_view name);

}  // namespace dyncomic
