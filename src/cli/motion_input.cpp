#include "dyncomic/cli/motion_input.h"

#include <charconv>
#include <iostream>
#include <optional>
#include <string_view>

#include "dyncomic/cli/commands.h"
#include "dyncomic/motion/normalize.h"

namespace dyncomic::cli {

void add_motion_input(CLI::App& command, MotionInput& input, bool with_up, bool with_frames) {
  command.add_option("MOTION", input.path, "BVH motion file ('-' reads standard input)")
      ->required();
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
