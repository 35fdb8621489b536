// `dyncomic info MOTION [--json]`: what a motion file holds.
#include <cstdio>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "dyncomic/cli/commands.h"
#include "dyncomic/cli/motion_input.h"
#include "dyncomic/cli/number_text.h"
#include "dyncomic/motion/normalize.h"

namespace dyncomic::cli {
namespace {

struct InfoOptions {
  MotionInput input;
  bool json = false;
};

void run_info(const InfoOptions& options) {
  const MotionSummary summary = describe_motion(options.input.path, load_options(options.input));
  for (const auto& warning : summary.warnings) std::cerr << warning << "\n";
  const std::string up_text(to_string(summary.up));
  const std::string unit(to_string(summary.unit_guess));

  const bool skeleton_only = summary.frame_count == 0;
  const std::string animation =
      summary.animation_index >= 0 ? summary.animations[summary.animation_index] : "";
  if (options.json) {
    nlohmann::ordered_json info;
    info["file"] = summary.file;
    info["format"] = summary.format;
    info["reader"] = summary.reader;
    if (!summary.animations.empty() || summary.animation_index >= 0) {
      info["animations"] = summary.animations;
      info["animation"] = summary.animation_index >= 0 ? nlohmann::ordered_json(animation)
                                                       : nlohmann::ordered_json();
      info["animation_index"] = summary.animation_index;
    }
    if (!summary.skeleton.empty()) info["skeleton"] = summary.skeleton;
    if (!summary.array.empty()) info["array"] = summary.array;
    info["subjects"] = summary.subjects;
    info["joints"] = summary.joints;
    info["end_sites"] = summary.end_sites;
    info["channels"] = summary.channels;
    info["frames"] = summary.frame_count;
    info["frame_time"] = summary.frame_time;
    info["fps"] =
        skeleton_only ? nlohmann::ordered_json() : nlohmann::ordered_json(1.0 / summary.frame_time);
    info["duration_s"] = summary.duration();
    info["up_axis"] = up_text;
    info["up_axis_source"] = summary.up_from_option ? "option" : "detected";
    info["height"] = summary.body_height;
    info["unit_guess"] = unit;
    info["helper_links"] = summary.helper_links;
    // File and joint names may hold invalid UTF-8: written as U+FFFD.
    std::cout << info.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
    return;
  }
  std::cout << "file        " << summary.file << "\n"
            << "format      " << summary.format << " (read by " << summary.reader << ")\n";
  if (!summary.animations.empty()) {
    std::cout << "animation   " << summary.animation_index << " '" << animation << "' of "
              << summary.animations.size() << ":";
    for (std::size_t a = 0; a < summary.animations.size(); ++a)
      std::cout << " " << a << " '" << summary.animations[a] << "'";
    std::cout << "\n";
  } else if (summary.animation_index < 0 && summary.format != "BVH" && summary.skeleton.empty() &&
             skeleton_only) {
    std::cout << "animation   none\n";
  }
  if (!summary.skeleton.empty()) {
    std::cout << "skeleton    " << summary.skeleton;
    if (!summary.array.empty()) std::cout << " (array '" << summary.array << "')";
    std::cout << "\n";
  }
  std::cout << "subjects    " << summary.subjects << "\n"
            << "joints      " << summary.joints << " (+ " << summary.end_sites << " end sites), "
            << summary.channels << " channels\n";
  if (skeleton_only) {
    std::cout << "frames      0: a skeleton only (up axis and height judged on its rest pose)\n";
  } else {
    std::cout << "frames      " << summary.frame_count << " at "
              << number_text("%.4g", 1.0 / summary.frame_time) << " fps (frame time "
              << number_text("%.7g", summary.frame_time) << " s)\n"
              << "duration    " << number_text("%.3f", summary.duration()) << " s\n";
  }
  std::cout << "up axis     " << up_text
            << (summary.up_from_option ? " (from --up)" : " (detected)") << "\n"
            << "height      " << number_text("%.4g", summary.body_height)
            << " file units (unit guess: " << unit << ")\n";
  if (!summary.helper_links.empty()) {
    std::cout << "helper links";
    for (const auto& link : summary.helper_links) std::cout << " " << link;
    std::cout << " (length changes: not drawn, not compared)\n";
  }
}

}  // namespace

void add_info_command(CLI::App& app) {
  auto options = std::make_shared<InfoOptions>();
  auto* command = app.add_subcommand(
      "info", "Show what a motion holds: subjects, joints, frames, duration, up axis, height");
  command->description(
      "Show what a motion holds: its format and the reader that read it, the animations of "
      "an FBX, glTF or Collada file (and which one is described), subjects, joints and end "
      "sites, frames and frame time, duration, the detected up axis, the body height in file "
      "units and a guess of the unit. A file with a skeleton but no frames is described at "
      "rest.");
  add_motion_input(*command, options->input, /*with_up=*/true, /*with_frames=*/false);
  command->add_flag("--json", options->json,
                    "Print JSON (keys: file, format, reader, animations, animation, "
                    "animation_index (FBX, glTF, Collada), skeleton, array (arrays), subjects, "
                    "joints, end_sites, channels, frames, frame_time, fps, duration_s, up_axis, "
                    "up_axis_source, height, unit_guess, helper_links)");
  command->callback([options] { run_info(*options); });
}

}  // namespace dyncomic::cli
