#include "dyncomic/motion/motion_format.h"

#include <array>
#include <utility>

#include "dyncomic/common/ascii.h"

namespace dyncomic {
namespace {

constexpr std::array<std::pair<std::string_view, MotionFormat>, 8> kExtensions{{
    {".bvh", MotionFormat::kBvh},
    {".fbx", MotionFormat::kFbx},
    {".gltf", MotionFormat::kGltf},
    {".glb", MotionFormat::kGltf},
    {".dae", MotionFormat::kCollada},
    {".npy", MotionFormat::kNpy},
    {".npz", MotionFormat::kNpz},
    {".json", MotionFormat::kPosesJson},
}};

constexpr std::array<std::pair<std::string_view, MotionFormat>, 9> kNames{{
    {"bvh", MotionFormat::kBvh},
    {"fbx", MotionFormat::kFbx},
    {"gltf", MotionFormat::kGltf},
    {"glb", MotionFormat::kGltf},
    {"collada", MotionFormat::kCollada},
    {"dae", MotionFormat::kCollada},
    {"npy", MotionFormat::kNpy},
    {"npz", MotionFormat::kNpz},
    {"json", MotionFormat::kPosesJson},
}};

}  // namespace

MotionFormat format_from_path(std::string_view path) {
  const auto slash = path.find_last_of('/');
  const std::string_view name = slash == std::string_view::npos ? path : path.substr(slash + 1);
  const auto dot = name.find_last_of('.');
  if (path == "-" || dot == std::string_view::npos || dot == 0) return MotionFormat::kBvh;
  const std::string extension = ascii_lower(name.substr(dot));
  for (const auto& [text, format] : kExtensions)
    if (extension == text) return format;
  return MotionFormat::kBvh;
}

std::optional<MotionFormat> parse_motion_format(std::string_view name) {
  const std::string lower = ascii_lower(name);
  for (const auto& [text, format] : kNames)
    if (lower == text) return format;
  return std::nullopt;
}

std::string_view format_title(MotionFormat format) {
  switch (format) {
    case MotionFormat::kBvh:
      return "BVH";
    case MotionFormat::kFbx:
      return "FBX";
    case MotionFormat::kGltf:
      return "glTF 2.0";
    case MotionFormat::kCollada:
      return "Collada";
    case MotionFormat::kNpy:
      return "NumPy .npy";
    case MotionFormat::kNpz:
      return "NumPy .npz";
    case MotionFormat::kPosesJson:
      return "dyncomic poses JSON";
    case MotionFormat::kAuto:
      break;
  }
  return "unknown";
}

std::string_view motion_format_names() {
  return "bvh, fbx, gltf, glb, collada, dae, npy, npz, json";
}

}  // namespace dyncomic
