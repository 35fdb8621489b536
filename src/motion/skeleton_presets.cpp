// Built-in skeletons and skeleton files (see skeleton_presets.h).
#include "dyncomic/motion/skeleton_presets.h"

#include <cmath>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "dyncomic/common/ascii.h"
#include "dyncomic/common/error.h"
#include "dyncomic/motion/input_file.h"
#include "dyncomic/motion/json_input.h"
#include "dyncomic/motion/normalize.h"

namespace dyncomic {
namespace {

// A skeleton file is a few kilobytes; anything this large is not one.
constexpr std::size_t kMaxSkeletonFileBytes = std::size_t{16} << 20;

// SMPL's kinematic tree (Loper et al. 2015): joint names and parents in the
// model's order, which HumanML3D (Guo et al. 2022) keeps for its first 22.
const std::vector<std::string> kSmplJoints = {
    "pelvis",     "left_hip",    "right_hip",    "spine1",      "left_knee",     "right_knee",
    "spine2",     "left_ankle",  "right_ankle",  "spine3",      "left_foot",     "right_foot",
    "neck",       "left_collar", "right_collar", "head",        "left_shoulder", "right_shoulder",
    "left_elbow", "right_elbow", "left_wrist",   "right_wrist", "left_hand",     "right_hand"};
const std::vector<int> kSmplParents = {-1, 0, 0, 0,  1,  2,  3,  4,  5,  6,  7,  8,
                                       9,  9, 9, 12, 13, 14, 16, 17, 18, 19, 20, 21};
// HumanML3D's frame rate (its motions are resampled to 20 fps).
constexpr double kHumanMl3dFps = 20.0;

// KIT-ML as HumanML3D processes it: 21 joints of the Master Motor Map body
// (root, BP, BT, BLN, BUN, LS, LE, LW, RS, RE, RW, LH, LK, LA, LMrot, LF,
// RH, RK, RA, RMrot, RF), left and right as its raw offsets place them.
const std::vector<std::string> kKitJoints = {
    "root",        "pelvis",     "thorax",         "neck",        "head",        "left_shoulder",
    "left_elbow",  "left_wrist", "right_shoulder", "right_elbow", "right_wrist", "left_hip",
    "left_knee",   "left_ankle", "left_ball",      "left_toe",    "right_hip",   "right_knee",
    "right_ankle", "right_ball", "right_toe"};
const std::vector<int> kKitParents = {-1, 0,  1,  2,  3,  3, 5,  6,  3,  8, 9,
                                      0,  11, 12, 13, 14, 0, 16, 17, 18, 19};
// KIT-ML's frame rate in HumanML3D's processing.
constexpr double kKitFps = 12.5;

[[noreturn]] void fail(const std::string& path, const std::string& message) {
  throw InputError({path, 0, 0}, message);
}

}  // namespace

std::optional<ArraySkeleton> builtin_skeleton(std::string_view name) {
  const std::string key = ascii_lower(name);
  if (key == "humanml3d") {
    return ArraySkeleton{"humanml3d",
                         {kSmplJoints.begin(), kSmplJoints.begin() + 22},
                         {kSmplParents.begin(), kSmplParents.begin() + 22},
                         kHumanMl3dFps,
                         std::nullopt};
  }
  if (key == "smpl24")
    return ArraySkeleton{"smpl24", kSmplJoints, kSmplParents, std::nullopt, std::nullopt};
  if (key == "kit") return ArraySkeleton{"kit", kKitJoints, kKitParents, kKitFps, std::nullopt};
  return std::nullopt;
}

std::string_view builtin_skeleton_names() { return "humanml3d, kit, smpl24"; }

std::string check_parents(const std::vector<int>& parents, const std::vector<std::string>& names) {
  const auto count = static_cast<int>(parents.size());
  auto label = [&](int j) {
    return "'" + (j < static_cast<int>(names.size()) ? names[j] : std::to_string(j)) + "'";
  };
  for (int j = 0; j < count; ++j) {
    if (parents[j] < -1 || parents[j] >= count) {
      return "joint " + label(j) + " has parent " + std::to_string(parents[j]) +
             ": expected -1 or a joint index from 0 to " + std::to_string(count - 1);
    }
  }
  // Walk up from every joint; a walk longer than the joint count is in a cycle.
  std::vector<std::uint8_t> state(parents.size(), 0);  // 0 unseen, 1 on this walk, 2 reaches a root
  for (int start = 0; start < count; ++start) {
    std::vector<int> walk;
    int j = start;
    while (j >= 0 && state[j] == 0) {
      state[j] = 1;
      walk.push_back(j);
      j = parents[j];
    }
    if (j >= 0 && state[j] == 1) {
      std::string cycle = label(j);
      for (int k = parents[j]; k != j; k = parents[k]) cycle += " -> " + label(k);
      return "parents form a cycle: " + cycle + " -> " + label(j);
    }
    for (int w : walk) state[w] = 2;
  }
  return "";
}

ArraySkeleton read_skeleton_file(const std::string& path) {
  const InputFile file(path, kMaxSkeletonFileBytes, "skeleton file");
  const nlohmann::json json = parse_json(file.bytes(), path);
  ArraySkeleton skeleton;
  skeleton.name = path;
  if (!json.is_object())
    fail(path, "expected a JSON object {\"joints\": [...], \"parents\": [...]}");
  const auto joints = json.find("joints");
  const auto parents = json.find("parents");
  if (joints == json.end() || !joints->is_array() || joints->empty())
    fail(path, "expected \"joints\": a list of joint names");
  if (parents == json.end() || !parents->is_array())
    fail(path, "expected \"parents\": a list of parent indices (-1 for a root)");
  for (std::size_t j = 0; j < joints->size(); ++j) {
    if (!(*joints)[j].is_string()) fail(path, "joints[" + std::to_string(j) + "] is not a name");
    skeleton.joints.push_back((*joints)[j].get<std::string>());
  }
  if (parents->size() != joints->size()) {
    fail(path, std::to_string(joints->size()) + " joints but " + std::to_string(parents->size()) +
                   " parents: expected one parent per joint");
  }
  for (std::size_t j = 0; j < parents->size(); ++j) {
    const auto& parent = (*parents)[j];
    if (!parent.is_number_integer())
      fail(path, "parents[" + std::to_string(j) + "] is not an integer (-1 for a root)");
    const auto value = parent.get<long long>();
    skeleton.parents.push_back(value < -1 || value >= static_cast<long long>(parents->size())
                                   ? -2
                                   : static_cast<int>(value));
    if (skeleton.parents.back() == -2) {
      fail(path, "parents[" + std::to_string(j) + "] is " + std::to_string(value) +
                     ": expected -1 or a joint index from 0 to " +
                     std::to_string(parents->size() - 1));
    }
  }
  if (const std::string problem = check_parents(skeleton.parents, skeleton.joints);
      !problem.empty())
    fail(path, problem);
  if (const auto fps = json.find("fps"); fps != json.end()) {
    if (!fps->is_number() || !(fps->get<double>() > 0) || !std::isfinite(fps->get<double>()))
      fail(path, "\"fps\" must be a positive number");
    skeleton.fps = fps->get<double>();
  }
  if (const auto up = json.find("up"); up != json.end()) {
    const auto axis = up->is_string() ? parse_up_axis(up->get<std::string>()) : std::nullopt;
    if (!axis) fail(path, "\"up\" must be one of y, z, x, -y, -z, -x");
    skeleton.up = axis;
  }
  return skeleton;
}

ArraySkeleton find_skeleton(const std::string& name) {
  if (auto builtin = builtin_skeleton(name)) return *builtin;
  std::error_code error;
  if (!name.empty() && std::filesystem::exists(name, error)) return read_skeleton_file(name);
  throw RequestError("skeleton", name,
                     name.empty()
                         ? "joint-position arrays need a skeleton: one of " +
                               std::string(builtin_skeleton_names()) +
                               ", or a JSON file {\"joints\", \"parents\"}"
                         : "no built-in skeleton (" + std::string(builtin_skeleton_names()) +
                               ") and no such file");
}

}  // namespace dyncomic
