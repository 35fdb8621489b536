// Motions for the tests, read the one way the library offers (motion/load.h):
// files as they are, and hand-written or generated BVH texts through a file
// of their own.
#pragma once

#include <filesystem>
#include <string>

#include "dyncomic/motion/load.h"

namespace dyncomic::testing {

// Options for a file's own axes and units (PoseSpace::kFile), before normalisation.
inline LoadOptions file_space() {
  LoadOptions options;
  options.space = PoseSpace::kFile;
  return options;
}

// load_motion(path, options).poses: normalised unless options say otherwise.
Poses load_poses(const std::filesystem::path& path, const LoadOptions& options = {});

// The poses of a BVH text, read by load_motion from a file `name` in a fresh
// temporary folder (removed again). Poses::source is that file's path, so
// captions and titles show `name`'s stem.
Poses load_poses_from_text(const std::string& text, const std::string& name = "test.bvh",
                           const LoadOptions& options = {});

}  // namespace dyncomic::testing
