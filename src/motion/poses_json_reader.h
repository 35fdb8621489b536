// Reading back what `dyncomic poses --format json` writes, so that any
// program can hand dyncomic joint positions:
//   {"frame_time": 0.05, "joints": [names], "parents": [index or -1],
//    "positions": [[[x, y, z], ...], ...]}
// and optionally "frames" (the source frame of each entry, evenly spaced),
// "up_axis" ("y", "z", ...) and "space" ("file" or "normalized": y-up).
// End sites are the joints named "End Site", as the writer names them.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "dyncomic/motion/poses.h"

namespace dyncomic {

struct PosesFile {
  Poses poses;               // in the file's space, bones marked
  std::optional<UpAxis> up;  // what the file says its up axis is
};

// Throws InputError for a file that is not such JSON (located where the
// JSON syntax breaks; naming the key otherwise), RequestError ("fps") where
// neither the file nor `fps` gives a frame rate. `fps` replaces the file's.
PosesFile read_poses_json_file(const std::string& path, std::optional<double> fps = std::nullopt,
                               std::vector<std::string>* warnings = nullptr);

}  // namespace dyncomic
