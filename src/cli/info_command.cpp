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

  if (options.json) {
    nlohmann::ordered_json info;
    info["file"] = summary.file;
    info["subjects"] = summary.subjects;
    info["joints"] = summary.joints;
    info["end_sites"] = summary.end_sites;
    info["channels"] = summary.channels;
    info["frames"] = summary.frame_count;
    info["frame_time"] = summary.frame_time;
    info["fps"] = 1.0 / summary.frame_time;
    info["duration_s"] = summary.duration();
    info["up_axis"] = up_text;
    info["up_axis_source"] = summary.up_from_option ? "option" : "detected";
    info["height"] = summary.body_height;
    info["unit_guess"] = unit;
    info["helper_links"] = summary.helper_links;
    std::cout << info.dump(2) << "\n";
    return;
  }
  std::cout << "file        " << summary.file << "\n"
            << "subjects    " << summary.subjects << "\n"
            << "joints      " << summary.joints << " (+ " << summary.end_sites << " end sites), "
            << summary.channels << " channels\n"
            << "frames      " << summary.frame_count << " at "
            << number_text("%.4g", 1.0 / summary.frame_time) << " fps (frame time "
            << number_text("%.7g", summary.frame_time) << " s)\n"
            << "duration    " << number_text("%.3f", summary.duration()) << " s\n"
            << "up axis     " << up_text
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
      "Show what a motion holds: subjects, joints and end sites, frames and frame time, "
      "duration, the detected up axis, the body height in file units and a guess of the unit.");
  add_motion_input(*command, options->input, /*with_up=*/true, /*with_frames=*/false);
  command->add_flag("--json", options->json,
                    "Print JSON (keys: file, subjects, joints, end_sites, channels, frames, "
                    "frame_time, fps, duration_s, up_axis, up_axis_source, height, unit_guess, "
                    "helper_links)");
  command->callback([options] { run_info(*options); });
}

}  // namespace dyncomic::cli
