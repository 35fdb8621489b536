#include "dyncomic/cli/motion_input.h"

#include <charconv>
#include <iostream>
#include <optional>
#include <string_view>

#include "dyncomic/cli/commands.h"
#include "dyncomic/motion/motion_format.h"
#include "dyncomic/motion/normalize.h"

namespace dyncomic::cli {

void add_jobs_option(CLI::App& command, int& jobs) {
  command
      .add_option("-j,--jobs", jobs,
                  "Threads that build the snapshot tree (default 0: one per core); the tree is "
                  "the same for every count")
      ->check(CLI::NonNegativeNumber)
      ->type_name("N");
}

void add_motion_input(CLI::App& command, MotionInput& input, bool with_up, bool with_frames) {
  command
      .add_option("MOTION", input.path,
                  "Motion file: BVH, FBX, glTF (.gltf, .glb), Collada (.dae), joint positions "
                  "(.npy, .npz, with --skeleton) or `dyncomic poses` JSON; '-' reads standard "
                  "input")
      ->required();
  command.add_option("--input-format", input.format,
                     "The motion's format when its extension does not say: bvh, fbx, gltf, glb, "
                     "collada, npy, npz or json");
  command
      .add_option("--fps", input.fps,
                  "Frames per second: replaces a BVH's Frame Time, samples an FBX/glTF/Collada "
                  "animation at this rate instead of its key rate, gives arrays their rate")
      ->check(CLI::PositiveNumber);
  command.add_option("--animation", input.animation,
                     "FBX, glTF, Collada: the animation to read, by name or 0-based index "
                     "(default: the first; `info` lists them)");
  command.add_option("--skeleton", input.skeleton,
                     "Joint-position arrays: humanml3d (22 SMPL joints, 20 fps), kit (21, 12.5 "
                     "fps), smpl24, or a JSON file {\"joints\", \"parents\", \"fps\", \"up\"}");
  command.add_option("--array", input.array,
                     ".npz: the array to read (default: the first of shape (frames, joints, 3))");
  if (with_up) {
    command.add_option("--up", input.up,
                       "The file's up axis: y, z, x, -y, -z or -x (default: detected from the "
                       "animated body, head above feet)");
  }
  if (with_frames) {
    command.add_option("--frames", input.frames,
                       "Only frames A:B of the file (0-based, inclusive; ':B' and 'A:' allowed)");
  }
}

LoadOptions load_options(const MotionInput& input, PoseSpace space) {
  LoadOptions options;
  options.space = space;
  if (!input.format.empty()) {
    const auto format = parse_motion_format(input.format);
    if (!format) {
      throw UsageError("--input-format expects " + std::string(motion_format_names()) + ", got '" +
                       input.format + "'");
    }
    options.format = *format;
  }
  if (input.fps > 0) options.fps = input.fps;
  options.animation = input.animation;
  options.skeleton = input.skeleton;
  options.array = input.array;
  if (!input.up.empty()) {
    options.up = parse_up_axis(input.up);
    if (!options.up) throw UsageError("--up expects y, z, x, -y, -z or -x, got '" + input.up + "'");
  }
  if (!input.frames.empty()) {
    // "A:B", either side may be empty; whether the frames exist is the
    // library's check (RequestError "frames"), made once the motion is read.
    const std::string_view text(input.frames);
    const auto colon = text.find(':');
    if (colon == std::string_view::npos || text.find(':', colon + 1) != std::string_view::npos)
      throw UsageError("--frames expects A:B (e.g. 0:299), got '" + input.frames + "'");
    const auto parse_side = [&](std::string_view side) -> std::optional<int> {
      if (side.empty()) return std::nullopt;
      int value = 0;
      const auto result = std::from_chars(side.data(), side.data() + side.size(), value);
      if (result.ec != std::errc() || result.ptr != side.data() + side.size() || value < 0) {
        throw UsageError("--frames expects non-negative frame numbers A:B, got '" + input.frames +
                         "'");
      }
      return value;
    };
    options.first_frame = parse_side(text.substr(0, colon));
    options.last_frame = parse_side(text.substr(colon + 1));
  }
  return options;
}

Poses load_poses(const MotionInput& input, PoseSpace space) {
  LoadedMotion loaded = load_motion(input.path, load_options(input, space));
  for (const auto& warning : loaded.warnings) std::cerr << warning << "\n";
  return std::move(loaded.poses);
}

}  // namespace dyncomic::cli
