// `dyncomic info MOTION [--json]`: what a motion file holds.
#include <cstdio>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "dyncomic/cli/commands.h"
#include "dyncomic/cli/motion_input.h"
#include "dyncomic/cli/number_text.h"
#include "dyncomic/motion/bvh_reader.h"
#include "dyncomic/motion/forward_kinematics.h"
#include "dyncomic/motion/frame_sampling.h"
#include "dyncomic/motion/normalize.h"

namespace dyncomic::cli {
namespace {

struct InfoOptions {
  MotionInput input;
  bool json = false;
};

void run_info(const InfoOptions& options) {
  std::optional<UpAxis> up;
  if (!options.input.up.empty()) {
    up = parse_up_axis(options.input.up);
    if (!up) throw UsageError("--up expects y, z, x, -y, -z or -x, got '" + options.input.up + "'");
  }
  std::vector<std::string> warnings;
  const Motion motion = read_bvh_file(options.input.path, &warnings);
  for (const auto& warning : warnings) std::cerr << warning << "\n";

  // Up axis, height and helper links are judged on evenly spaced frames
  // (motion/frame_sampling.h), so only those need posing here.
  const std::vector<int> frames = sample_frames(motion.frame_count, kAnalysisFrames);
  const Poses poses = normalize_poses(compute_world_positions(motion, frames), up);

  int joints = 0, end_sites = 0, subjects = 0;
  std::vector<std::string> helper_links;
  for (int j = 0; j < poses.joint_count(); ++j) {
    (poses.is_end_site[j] ? end_sites : joints) += 1;
    if (poses.parents[j] < 0) {
      ++subjects;
    } else if (poses.is_helper_link[j]) {
      // Zero-length links (coincident joints) are harmless; a link whose
      // length changes is a helper the method leaves out: worth saying.
      helper_links.push_back(poses.joint_names[poses.parents[j]] + "->" + poses.joint_names[j]);
    }
  }
  const double duration = motion.frame_count * motion.frame_time;
  const std::string up_text(to_string(poses.file_up));
  const std::string unit(to_string(poses.unit_guess));

  if (options.json) {
    nlohmann::ordered_json info;
    info["file"] = motion.source;
    info["subjects"] = subjects;
    info["joints"] = joints;
    info["end_sites"] = end_sites;
    info["channels"] = motion.skeleton.channel_count;
    info["frames"] = motion.frame_count;
    info["frame_time"] = motion.frame_time;
    info["fps"] = 1.0 / motion.frame_time;
    info["duration_s"] = duration;
    info["up_axis"] = up_text;
    info["up_axis_source"] = up ? "option" : "detected";
    info["height"] = poses.body_height;
    info["unit_guess"] = unit;
    info["helper_links"] = helper_links;
    std::cout << info.dump(2) << "\n";
    return;
  }
  std::cout << "file        " << motion.source << "\n"
            << "subjects    " << subjects << "\n"
            << "joints      " << joints << " (+ " << end_sites << " end sites), "
            << motion.skeleton.channel_count << " channels\n"
            << "frames      " << motion.frame_count << " at "
            << number_text("%.4g", 1.0 / motion.frame_time) << " fps (frame time "
            << number_text("%.7g", motion.frame_time) << " s)\n"
            << "duration    " << number_text("%.3f", duration) << " s\n"
            << "up axis     " << up_text << (up ? " (from --up)" : " (detected)") << "\n"
            << "height      " << number_text("%.4g", poses.body_height)
            << " file units (unit guess: " << unit << ")\n";
  if (!helper_links.empty()) {
    std::cout << "helper links";
    for (const auto& link : helper_links) std::cout << " " << link;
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
