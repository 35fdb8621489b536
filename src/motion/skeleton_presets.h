// Skeletons for joint-position arrays, which store positions but no links:
// built-in ones for the common datasets, or a JSON file of the user's.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dyncomic/motion/poses.h"

namespace dyncomic {

struct ArraySkeleton {
  std::string name;                 // "humanml3d", or the file it was read from
  std::vector<std::string> joints;  // names, in the array's joint order
  std::vector<int> parents;         // per joint: its parent's index, -1 for a root; no cycles
  std::optional<double> fps;        // the dataset's frame rate, where it fixes one
  std::optional<UpAxis> up;         // the dataset's up axis, where it says one
};

// The built-in skeletons:
// - "humanml3d": the 22-joint SMPL body chain HumanML3D keeps (pelvis ...
//   right_wrist), 20 fps;
// - "kit": KIT-ML's 21 joints (the Master Motor Map body as HumanML3D
//   processes it), 12.5 fps;
// - "smpl24": SMPL's 24 joints (the 22 and both hands), no fixed rate.
// nullopt for another name (any letter case).
std::optional<ArraySkeleton> builtin_skeleton(std::string_view name);
std::string_view builtin_skeleton_names();  // "humanml3d, kit, smpl24"

// A skeleton file: {"joints": [names], "parents": [index or -1], "fps": 20,
// "up": "y"} ("fps" and "up" optional). Throws InputError (located where
// the JSON itself is broken) for a file that is not such a skeleton:
// parents out of range or forming a cycle, names missing.
ArraySkeleton read_skeleton_file(const std::string& path);

// `name` as a built-in skeleton, else as a skeleton file. Throws
// RequestError ("skeleton") when it is neither, InputError for a bad file.
ArraySkeleton find_skeleton(const std::string& name);

// Checks that `parents` (one per joint) name joints or -1 and form no cycle;
// returns "" or what is wrong ("parents form a cycle: 'a' -> 'b' -> 'a'").
std::string check_parents(const std::vector<int>& parents, const std::vector<std::string>& names);

}  // namespace dyncomic
