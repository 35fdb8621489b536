// The motion file formats dyncomic reads, and how a file's format is told.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace dyncomic {

enum class MotionFormat : std::uint8_t {
  kAuto,       // from the file's extension (format_from_path)
  kBvh,        // Biovision Hierarchy: our own reader (bvh_reader.h)
  kFbx,        // Autodesk FBX, binary or ASCII: Assimp (assimp_reader.h)
  kGltf,       // glTF 2.0, .gltf (JSON + buffers) or .glb (binary): Assimp
  kCollada,    // Collada .dae: Assimp
  kNpy,        // NumPy array of joint positions (npy_reader.h)
  kNpz,        // NumPy archive holding such an array (npy_reader.h)
  kPosesJson,  // `dyncomic poses --format json` output (poses_json_reader.h)
};

// The format an extension names (".bvh", ".FBX", ".glb", ...; case does not
// matter). "-" (standard input), names without an extension and extensions
// no other format claims are BVH, as every file was before other formats
// were read (BVH files are found named .txt or with no extension at all).
MotionFormat format_from_path(std::string_view path);

// The --input-format names: "bvh", "fbx", "gltf" (also "glb"), "collada"
// (also "dae"), "npy", "npz", "json"; nullopt for anything else.
std::optional<MotionFormat> parse_motion_format(std::string_view name);
// The format as `info` names it: "BVH", "FBX", "glTF 2.0", ...
std::string_view format_title(MotionFormat format);
// Every name parse_motion_format accepts, for messages: "bvh, fbx, ...".
std::string_view motion_format_names();

// Whether Assimp reads the format (FBX, glTF, Collada).
inline bool is_scene_format(MotionFormat format) {
  return format == MotionFormat::kFbx || format == MotionFormat::kGltf ||
         format == MotionFormat::kCollada;
}

}  // namespace dyncomic
