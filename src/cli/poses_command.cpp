// `dyncomic poses MOTION`: export world joint positions as JSON or CSV.
#include <charconv>
#include <memory>
#include <set>

#include <nlohmann/json.hpp>

#include "dyncomic/cli/commands.h"
#include "dyncomic/cli/motion_input.h"
#include "dyncomic/cli/output.h"
#include "dyncomic/motion/normalize.h"

namespace dyncomic::cli {
namespace {

struct PosesOptions {
  MotionInput input;
  int every = 1;
  std::string space = "file";
  std::string format;  // "" = from the output's extension, else json
  std::string output = "-";
};

void append_number(std::string& out, double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

// Times are products of a frame index and a frame time printed with about 7
// digits: 9 significant digits show them without binary noise (1.66667,
// not 1.6666699999999999).
void append_time(std::string& out, double seconds) {
  char buffer[32];
  const auto result =
      std::to_chars(buffer, buffer + sizeof buffer, seconds, std::chars_format::general, 9);
  out.append(buffer, result.ptr);
}

// Column names: end sites take their parent's name plus "_end" (then "_end2", ...).
std::vector<std::string> csv_joint_names(const Poses& poses) {
  std::vector<std::string> names;
  std::set<std::string> used;
  for (int j = 0; j < poses.joint_count(); ++j) {
    std::string name = poses.joint_names[j];
    if (poses.is_end_site[j]) {
      const std::string base =
          (poses.parents[j] >= 0 ? poses.joint_names[poses.parents[j]] : "") + "_end";
      name = base;
      for (int n = 2; used.count(name); ++n) name = base + std::to_string(n);
    }
    used.insert(name);
    names.push_back(std::move(name));
  }
  return names;
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

std::string to_csv(const Poses& poses, const std::vector<int>& frames) {
  std::string out = "frame,time";
  for (const auto& name : csv_joint_names(poses))
    for (const char* axis : {".x", ".y", ".z"}) out += "," + csv_field(name + axis);
  out += "\n";
  for (int f : frames) {
    const int source_frame = poses.first_source_frame + f;
    out += std::to_string(source_frame);
    out += ',';
    append_time(out, source_frame * poses.frame_time);
    for (const Eigen::Vector3d& p : poses.frame(f)) {
      for (int axis = 0; axis < 3; ++axis) {
        out += ',';
        append_number(out, p[axis]);
      }
    }
    out += '\n';
  }
  return out;
}

std::string to_json(const Poses& poses, const std::vector<int>& frames, const std::string& space) {
  nlohmann::ordered_json json;
  json["source"] = poses.source;
  json["space"] = space;
  json["up_axis"] = space == "file" ? std::string(to_string(poses.file_up)) : std::string("y");
  json["frame_count"] = poses.frame_count;
  json["frame_time"] = poses.frame_time;
  json["joints"] = poses.joint_names;
  json["parents"] = poses.parents;
  // Built apart, then moved in: an ordered_json object is a vector, so a
  // reference to one member dies when the next member is added.
  auto frame_list = nlohmann::ordered_json::array();
  auto positions = nlohmann::ordered_json::array();
  for (int f : frames) {
    frame_list.push_back(poses.first_source_frame + f);
    auto& frame = positions.emplace_back(nlohmann::ordered_json::array());
    for (const Eigen::Vector3d& p : poses.frame(f)) frame.push_back({p.x(), p.y(), p.z()});
  }
  json["frames"] = std::move(frame_list);
  json["positions"] = std::move(positions);
  // Joint names may hold invalid UTF-8 (a BVH is bytes): written as U+FFFD.
  return json.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

void run_poses(const PosesOptions& options) {
  std::string format = options.format;
  if (format.empty()) {
    const auto& out = options.output;
    format = out.size() > 4 && out.compare(out.size() - 4, 4, ".csv") == 0 ? "csv" : "json";
  }
  const std::string inputs[] = {options.input.path};
  check_output_path("-o", options.output, inputs);
  const bool file_space = options.space == "file";
  Poses poses = load_poses(options.input, file_space ? PoseSpace::kFile : PoseSpace::kNormalized);
  if (!file_space) poses.file_up = UpAxis::kPosY;
  std::vector<int> frames;
  for (int f = 0; f < poses.frame_count; f += options.every) frames.push_back(f);
  write_output(options.output,
               format == "csv" ? to_csv(poses, frames) : to_json(poses, frames, options.space));
}

}  // namespace

void add_poses_command(CLI::App& app) {
  auto options = std::make_shared<PosesOptions>();
  auto* command = app.add_subcommand("poses", "Export world positions of every joint and end site");
  command->description(
      "Export the world position of every joint and end site at every frame (after forward "
      "kinematics).\nJSON: {source, space, up_axis, frame_count, frame_time, joints (file order, "
      "end sites "
      "named 'End Site'), parents (index of each joint's parent, -1 for a root), frames "
      "(0-based file frames), positions[i][j] = [x, y, z]}; dyncomic reads it back as a "
      "motion.\n"
      "CSV: one row per frame: frame,time,<joint>.x,<joint>.y,<joint>.z,... (end sites are "
      "named after their parent plus '_end').");
  add_motion_input(*command, options->input);
  command->add_option("--every", options->every, "Keep every N-th frame (default 1)")
      ->check(CLI::Range(1, 1 << 30));
  command
      ->add_option("--space", options->space,
                   "file: the file's own axes and units (default); normalized: y-up, file units")
      ->check(CLI::IsMember({"file", "normalized"}));
  command
      ->add_option("--format", options->format,
                   "json or csv (default: csv when the output ends in .csv, else json)")
      ->check(CLI::IsMember({"json", "csv"}));
  command->add_option("-o,--output", options->output,
                      "Output file ('-', the default, is standard output)");
  command->callback([options] { run_poses(*options); });
}

}  // namespace dyncomic::cli
