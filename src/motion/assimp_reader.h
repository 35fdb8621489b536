// Reading FBX (binary and ASCII), glTF 2.0 (.gltf, .glb) and Collada (.dae)
// through Assimp: the animated node hierarchy as world positions.
//
// The skeleton is the node hierarchy, not the skin's bone list (which Assimp
// fills only for bones that deform vertices, and which skeleton-only mocap
// files from Mixamo or MotionBuilder lack): the nodes that the chosen
// animation moves or that are skin joints, their ancestors up to their
// common root, and the mesh-free nodes hanging below them (end sites such
// as Blender's "_end" leaves). Meshes, cameras and lights are ignored.
#pragma once

#include <chrono>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "dyncomic/motion/motion_format.h"
#include "dyncomic/motion/poses.h"

namespace dyncomic {

// Every file one import opens (a .gltf's buffers included) may hold this
// much in all: the largest real captures we know as FBX or glTF are a few
// hundred megabytes (a 20-minute glTF of a 31-joint skeleton is 96 MB), and
// Assimp keeps the whole file and its parsed form in memory.
inline constexpr std::size_t kMaxSceneFileBytes = std::size_t{1} << 30;

struct SceneReadOptions {
  MotionFormat format = MotionFormat::kGltf;  // kFbx, kGltf or kCollada
  // Sample at this rate (frames per second) instead of the animation's own key rate.
  std::optional<double> fps;
  // The animation to read: its name, or its 0-based index as text; "" = the first.
  std::string animation;
  // The bytes one import may open in all; over it the import stops (InputError).
  std::size_t max_file_bytes = kMaxSceneFileBytes;
  // Stops an import that takes longer (checked whenever Assimp reports
  // progress, so a parser stuck between reports is not stopped); nullopt: no limit.
  std::optional<std::chrono::milliseconds> time_limit;
};

struct SceneMotion {
  // Positions in the scene's own axes and units (after Assimp's own
  // conversions), bones marked. Without an animation (has_animation false)
  // one frame: the rest pose of the nodes.
  Poses poses;
  bool has_animation = false;
  std::vector<std::string> animations;  // the file's animations, by name ("" unnamed)
  int animation_index = -1;             // the one read; -1 without an animation
  std::string reader;                   // "Assimp 5.2.5"
};

// Reads `path` ("-": standard input, then the format is options.format).
// Throws InputError ("file: message", one line) for anything Assimp cannot
// read and for a scene without a skeleton; RequestError ("animation") for an
// animation the file does not hold, ("fps") for a rate that is not positive.
SceneMotion read_scene_file(const std::string& path, const SceneReadOptions& options,
                            std::vector<std::string>* warnings = nullptr);

}  // namespace dyncomic
