// Every format other than BVH through the command, the way a user runs it:
// the malformed corpus (exit 1, one line naming the file, nothing written),
// the hand-made fixtures, and the real motions exported by Assimp.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numbers>
#include <unistd.h>

#include <Eigen/Geometry>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "dyncomic/motion/bvh_reader.h"
#include "dyncomic/motion/load.h"
#include "dyncomic/snapshot/body_model.h"
#include "dyncomic/snapshot/segmentation.h"

#include "motion/format_fixtures.h"
#include "support/run_command.h"
#include "support/shared_data.h"

namespace dyncomic {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) {
  const auto dir =
      fs::temp_directory_path() / ("dyncomic-test-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(FormatInput, EachMalformedCaseExitsOneWithOneLineNamingTheFile) {
  const auto dir = temp_dir("formats");
  const auto cases = testing::format_malformed_cases(dir);
  EXPECT_GE(cases.size(), 20u);
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const fs::path motion = dir / c.file;
    const fs::path named = c.error_in.empty() ? motion : dir / c.error_in;
    for (const char* command : {"info", "poses"}) {
      std::vector<std::string> args{command, motion.string()};
      args.insert(args.end(), c.options.begin(), c.options.end());
      if (std::string(command) == "poses")
        args.insert(args.end(), {"-o", (dir / "out.json").string()});
      const auto result = testing::run_dyncomic(args, "", 60);
      EXPECT_EQ(result.exit_code, 1) << command << ": " << result.err;
      EXPECT_EQ(result.err, named.string() + c.where + ": " + c.message + "\n") << command;
      EXPECT_EQ(result.out, "");
      EXPECT_FALSE(fs::exists(dir / "out.json"));
    }
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace dyncomic

namespace dyncomic {
namespace {

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

nlohmann::json run_json(const std::vector<std::string>& args) {
  const auto result = testing::run_dyncomic(args);
  EXPECT_EQ(result.exit_code, 0) << args[0] << " " << args[1] << ": " << result.err;
  return result.exit_code == 0 ? nlohmann::json::parse(result.out) : nlohmann::json();
}

// The BVH as Assimp 5.2's FBX exporter can write it: that exporter writes
// the scene's root node as the FBX document root, dropping its animation,
// and writes each key at (its tick) seconds. So the file's root is wrapped
// in a still joint and the frame time set to one second (one tick).
std::string fbx_ready_bvh(const std::string& bvh) {
  const auto root = bvh.find("ROOT");
  const auto motion = bvh.find("MOTION");
  std::string text = "HIERARCHY\nROOT FbxScene\n{\n OFFSET 0 0 0\n CHANNELS 0\n JOINT" +
                     bvh.substr(root + 4, motion - root - 4) + "}\n";
  std::string rest = bvh.substr(motion);
  const auto time = rest.find("Frame Time:");
  const auto line_end = rest.find('\n', time);
  rest.replace(time, line_end - time, "Frame Time: 1");
  return text + rest;
}

struct Comparison {
  double max_error = 0;             // × body height, over every frame and joint
  std::vector<double> frame_error;  // per frame, the largest over its joints
  bool same_joints = false;
};

// Positions of `exported` against `reference` (both `poses --space file`),
// joint by joint in order: same names, or an end site against the node
// Assimp's BVH importer names "EndSite_<parent>".
Comparison compare_poses(const nlohmann::json& reference, const nlohmann::json& exported,
                         double height) {
  Comparison comparison;
  const auto& names = reference["joints"];
  const auto& other = exported["joints"];
  comparison.same_joints = names.size() == other.size();
  for (std::size_t j = 0; comparison.same_joints && j < names.size(); ++j) {
    const bool end = names[j] == "End Site" && other[j].get<std::string>().starts_with("EndSite_");
    if (names[j] != other[j] && !end) comparison.same_joints = false;
  }
  if (!comparison.same_joints) return comparison;
  const auto& a = reference["positions"];
  const auto& b = exported["positions"];
  EXPECT_EQ(a.size(), b.size());
  comparison.frame_error.assign(std::min(a.size(), b.size()), 0.0);
  for (std::size_t f = 0; f < std::min(a.size(), b.size()); ++f) {
    for (std::size_t j = 0; j < names.size(); ++j) {
      double squared = 0;
      for (int axis = 0; axis < 3; ++axis) {
        const double d = a[f][j][axis].get<double>() - b[f][j][axis].get<double>();
        squared += d * d;
      }
      comparison.frame_error[f] = std::max(comparison.frame_error[f], std::sqrt(squared) / height);
    }
    comparison.max_error = std::max(comparison.max_error, comparison.frame_error[f]);
  }
  return comparison;
}

// The positions every format must reproduce, × body height (the bound).
constexpr double kRoundTripError = 1e-4;

// Assimp 5.2's FBX exporter writes each rotation key as XYZ Euler angles
// (R = Rz·Ry·Rx) that it decomposes in float (ai_real) from the float
// quaternion its BVH importer made: Y = asin(−R₂₀), X and Z from atan2 of
// entries divided by cos Y. Near Y = ±90° (gimbal lock) that divides the
// float rounding of R (a few 1e-8) by cos Y, and within about 0.02° float
// asin gives exactly ±90°, dropping the rest: the file itself is off the
// BVH there, whoever reads it (docs/motion.md, "The ASCII FBX round trip":
// the file's own numbers put the hand of bandai-1 walk_giant_001 1.37e-4 ×
// body height off at frame 189, where Shoulder_L is 0.023° from the lock,
// and dyncomic reads those numbers to 3e-7). Frames where a joint's
// rotation lies within this angle of the lock ...
constexpr double kGimbalLockDegrees = 0.1;
// ... may be off by this rotation (radians) at that joint, times the reach
// of the limb below it: the snap drops up to √(2·δ) for a float rounding δ
// of R₂₀ up to 2.4e-7 (two ulps of 1), 6.9e-4; above the snap the error is
// δ / cos Y, no larger. Elsewhere the bound stays kRoundTripError: over the
// 184 real motions, frames farther than 0.1° from the lock are at most
// 2.5e-5 off.
constexpr double kGimbalLockRotationError = 7e-4;

// Per frame, what the FBX exporter's gimbal lock may add to the error (×
// body height): for each joint whose rotation (the BVH's channels composed
// in order) lies within kGimbalLockDegrees of Y = ±90° of the XYZ Euler
// angles, kGimbalLockRotationError times the distance from it to the
// farthest joint below it. `positions` is the BVH's `poses` JSON.
std::vector<double> gimbal_lock_allowance(const fs::path& bvh, const nlohmann::json& positions,
                                          double height) {
  const Motion motion = read_bvh_file(bvh.string());
  const auto& joints = motion.skeleton.joints;
  const double lock_cosine = std::cos(kGimbalLockDegrees * std::numbers::pi / 180);
  std::vector<double> allowance(static_cast<std::size_t>(motion.frame_count), 0.0);
  for (int f = 0; f < motion.frame_count; ++f) {
    const auto values = motion.frame(f);
    for (int j = 0; j < motion.skeleton.joint_count(); ++j) {
      const Joint& joint = joints[static_cast<std::size_t>(j)];
      Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
      bool rotates = false;
      for (std::size_t c = 0; c < joint.channels.size(); ++c) {
        const Channel channel = joint.channels[c];
        if (channel < Channel::kXrotation) continue;
        const Eigen::Vector3d axis = channel == Channel::kXrotation   ? Eigen::Vector3d::UnitX()
                                     : channel == Channel::kYrotation ? Eigen::Vector3d::UnitY()
                                                                      : Eigen::Vector3d::UnitZ();
        const double degrees = values[static_cast<std::size_t>(joint.first_channel) + c];
        rotation = rotation * Eigen::AngleAxisd(degrees * std::numbers::pi / 180, axis);
        rotates = true;
      }
      if (!rotates || std::abs(rotation(2, 0)) < lock_cosine) continue;
      const auto at = [&](int k) {
        const auto& p = positions[static_cast<std::size_t>(f)][static_cast<std::size_t>(k)];
        return Eigen::Vector3d(p[0].get<double>(), p[1].get<double>(), p[2].get<double>());
      };
      double reach = 0;
      for (int k = j + 1; k < motion.skeleton.joint_count(); ++k) {
        int up = joints[static_cast<std::size_t>(k)].parent;
        while (up > j) up = joints[static_cast<std::size_t>(up)].parent;
        if (up == j) reach = std::max(reach, (at(k) - at(j)).norm());
      }
      allowance[static_cast<std::size_t>(f)] += kGimbalLockRotationError * reach / height;
    }
  }
  return allowance;
}

// The snapshot tree's nodes: frame range and children of each.
std::vector<std::array<int, 4>> tree_nodes(const fs::path& motion, const fs::path& json,
                                           const std::vector<std::string>& options = {}) {
  std::vector<std::string> args{"tree", motion.string(), "--json", json.string()};
  args.insert(args.end(), options.begin(), options.end());
  const auto result = testing::run_dyncomic(args);
  EXPECT_EQ(result.exit_code, 0) << motion << ": " << result.err;
  std::vector<std::array<int, 4>> nodes;
  if (result.exit_code != 0) return nodes;
  EXPECT_TRUE(fs::exists(json));
  const nlohmann::json tree = nlohmann::json::parse(read_text(json));
  for (const auto& node : tree["nodes"]) {
    const auto& children = node["children"];
    nodes.push_back({node["first"].get<int>(), node["last"].get<int>(),
                     children.empty() ? -1 : children[0].get<int>(),
                     children.empty() ? -1 : children[1].get<int>()});
  }
  return nodes;
}

// Every folder and skeleton kind of ../shared/data: CMU units and 31 joints,
// a 100-joint Character Creator rig with a z-up rest pose, Bandai's six
// channels per joint and helper root, and both z-up copies; and the two
// whose FBX export is off by more than kRoundTripError at a frame near
// gimbal lock (kGimbalLockDegrees). bench/motion/round_trip.sh runs every
// file.
constexpr const char* kRoundTripMotions[] = {
    "cmu-131/131_01.bvh",
    "cmu-cc/002_01.bvh",
    "bandai-1/data/dataset-1_walk_normal_001.bvh",
    "zup/131_02_zup.bvh",
    "zup/dataset-1_run_normal_001_zup.bvh",
    "bandai-1/data/dataset-1_walk_giant_001.bvh",
    "bandai-1/data/dataset-1_dash_childish_001.bvh",
};

TEST(FormatInput, RealMotionsExportedByAssimpReadBackAsTheBvh) {
  DYNCOMIC_REQUIRE_SHARED_DATA();
  if (!testing::have_program("assimp"))
    GTEST_SKIP() << "round trip skipped: `assimp` (Debian assimp-utils) is not installed";
  const auto dir = temp_dir("round-trip");
  // DYNCOMIC_ROUND_TRIP_ALL=1 (bench/motion/round_trip.sh): every BVH file.
  std::vector<fs::path> motions;
  if (std::getenv("DYNCOMIC_ROUND_TRIP_ALL")) {
    motions = testing::shared_bvh_files();
  } else {
    for (const char* relative : kRoundTripMotions)
      motions.push_back(testing::shared_data_dir() / relative);
  }
  for (const fs::path& bvh : motions) {
    const std::string relative = fs::relative(bvh, testing::shared_data_dir()).string();
    SCOPED_TRACE(relative);
    const std::string stem = bvh.stem().string();
    const double height = run_json({"info", "--json", bvh.string()})["height"].get<double>();
    const nlohmann::json reference = run_json({"poses", "--space", "file", bvh.string()});
    const auto reference_tree = tree_nodes(bvh, dir / "reference.tree.json");
    const std::vector<double> lock_allowance =
        gimbal_lock_allowance(bvh, reference["positions"], height);

    const fs::path wrapped = dir / (stem + ".fbx-ready.bvh");
    std::ofstream(wrapped, std::ios::binary) << fbx_ready_bvh(read_text(bvh));
    struct Export {
      const char* format;
      fs::path source, file;
    };
    for (const Export& e :
         {Export{"gltf2", bvh, dir / (stem + ".gltf")}, Export{"glb2", bvh, dir / (stem + ".glb")},
          Export{"fbxa", wrapped, dir / (stem + ".fbx")}}) {
      SCOPED_TRACE(e.file.filename().string());
      const auto exported = testing::run_program(
          "assimp", {"export", e.source.string(), e.file.string(), std::string("-f") + e.format});
      ASSERT_EQ(exported.exit_code, 0) << exported.err;
      const nlohmann::json poses = run_json({"poses", "--space", "file", e.file.string()});
      const Comparison comparison = compare_poses(reference, poses, height);
      EXPECT_TRUE(comparison.same_joints) << poses["joints"].dump();
      const bool fbx = std::string(e.format) == "fbxa";
      // Every frame within kRoundTripError; FBX frames near gimbal lock
      // within what the exporter's float Euler angles lose there, too.
      int over = 0, near_lock = 0;
      for (std::size_t f = 0; f < comparison.frame_error.size(); ++f) {
        const double error = comparison.frame_error[f];
        const double allowed = fbx && f < lock_allowance.size() ? lock_allowance[f] : 0.0;
        near_lock += allowed > 0;
        if (error < kRoundTripError) continue;
        ++over;
        EXPECT_LT(error, kRoundTripError + allowed)
            << "frame " << f << (allowed > 0 ? " (near gimbal lock)" : "");
      }
      std::cout << "[ round trip ] " << relative << " " << e.format << ": max error "
                << comparison.max_error << " x body height";
      if (fbx)
        std::cout << "; " << near_lock << " frame(s) near gimbal lock, " << over << " over 1e-4";
      std::cout << "\n";
      // The FBX keys are a second apart (see fbx_ready_bvh): its tree is the
      // BVH's at that frame rate.
      const auto expected_tree =
          fbx ? tree_nodes(bvh, dir / "reference-1fps.tree.json", {"--fps", "1"}) : reference_tree;
      EXPECT_EQ(tree_nodes(e.file, dir / "exported.tree.json"), expected_tree);
    }
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace dyncomic

namespace dyncomic {
namespace {

// HumanML3D's 22 joints (pelvis, left_hip, right_hip, spine1, ...,
// right_wrist) as joints of a BVH skeleton: the subset a HumanML3D-style
// array of that capture would hold, for the rigs of ../shared/data that have
// one (Character Creator's puts twist joints between neck and head and along
// the spine, so that no 22 of its joints are HumanML3D's chain).
using HumanMl3dJoints = std::array<const char*, 22>;
constexpr HumanMl3dJoints kCmuJoints = {
    "Hips",      "LeftHip",    "RightHip",    "lowerback", "LeftKnee",     "RightKnee",
    "Chest",     "LeftAnkle",  "RightAnkle",  "Chest2",    "LeftToe",      "RightToe",
    "Neck",      "LeftCollar", "RightCollar", "Head",      "LeftShoulder", "RightShoulder",
    "LeftElbow", "RightElbow", "LeftWrist",   "RightWrist"};
// Bandai's body is HumanML3D's but for one chest joint (spine2 = spine3).
constexpr HumanMl3dJoints kBandaiJoints = {
    "Hips",       "UpperLeg_L", "UpperLeg_R", "Spine", "LowerLeg_L", "LowerLeg_R",
    "Chest",      "Foot_L",     "Foot_R",     "Chest", "Toes_L",     "Toes_R",
    "Neck",       "Shoulder_L", "Shoulder_R", "Head",  "UpperArm_L", "UpperArm_R",
    "LowerArm_L", "LowerArm_R", "Hand_L",     "Hand_R"};

// The motions the suite checks: CMU (whose hands, fingers, thumbs and end
// sites the array lacks) and three of Bandai (end sites only), the two
// whose cuts differ among them (see kCutFrames).
// DYNCOMIC_HUMANML3D_ALL=1 checks every BVH file of ../shared/data with a
// CMU or Bandai rig (179 of 184).
constexpr const char* kHumanMl3dMotions[] = {
    "cmu-131/131_03.bvh",
    "bandai-1/data/dataset-1_walk_normal_001.bvh",
    "bandai-1/data/dataset-1_dance-short_normal_001.bvh",
    "bandai-1/data/dataset-1_call_normal_001.bvh",
};

// Where the array's cuts may differ from the capture's by more than
// kCutFrames: only where the capture's own speed leaves the cut open (the
// array's 22 joints weigh the body otherwise than the capture's, the wire
// of docs/method.md without the hands, fingers and end sites, and its body
// height is the head joint's, not the top of the head's). Two ways:
// - a cut moves to another speed minimum of the capture within kCutFrames
//   of the array's cut, as deep as the capture's (within kEquallyDeep),
//   with no dip between them that the segmentation counts (kMinDipSpeed of
//   snapshot/segmentation.cpp): it keeps the lower of two such minima, and
//   the array's speed can swap them. cmu-131 131_03, frames 716 and 749:
//   0.2844 and 0.2889 h/s, a bump of 0.3072 between; the array's minima at
//   717 and 748, 0.2967 and 0.2902;
// - one tree has a cut the other lacks where the capture's dip is within
//   kMarginalDip of the segmentation's threshold (max(kMinDipSpeed,
//   kMinDipFraction × peak)): bandai-1 call_normal_001, frame 107, a dip
//   of 0.0293 h/s in the capture, 0.0301 in the array, against 0.03.
constexpr int kCutFrames = 3;
constexpr double kEquallyDeep = 0.02;
constexpr double kMinDipSpeed = 0.03;
constexpr double kMinDipFraction = 0.05;
constexpr double kMarginalDip = 0.05;

// A motion's name in ../shared/data.
std::string shared_name(const fs::path& motion) {
  return fs::relative(motion, testing::shared_data_dir()).string();
}

// The last frame of every leaf of a tree, in order.
std::vector<int> leaf_ends(const std::vector<std::array<int, 4>>& nodes) {
  std::vector<int> ends;
  for (const auto& node : nodes)
    if (node[2] < 0) ends.push_back(node[1]);
  std::sort(ends.begin(), ends.end());
  return ends;
}

// Whether `speed` has, within kCutFrames of `other`, a local minimum as
// deep as the one at `cut` with no counted dip between them.
bool equally_deep_minimum(const std::vector<double>& speed, int cut, int other) {
  const int n = static_cast<int>(speed.size());
  for (int f = std::max(1, other - kCutFrames); f <= std::min(n - 2, other + kCutFrames); ++f) {
    if (!(speed[f] <= speed[f - 1] && speed[f] <= speed[f + 1])) continue;
    const double deeper = std::min(speed[f], speed[cut]), higher = std::max(speed[f], speed[cut]);
    const double bump =
        *std::max_element(speed.begin() + std::min(f, cut), speed.begin() + std::max(f, cut) + 1);
    if (higher <= deeper * (1 + kEquallyDeep) && bump - higher < kMinDipSpeed) return true;
  }
  return false;
}

// Whether the capture's speed dip at `frame` (its lowest within kCutFrames)
// between the cuts `before` and `after` is within kMarginalDip of the
// depth the segmentation asks for.
bool marginal_dip(const std::vector<double>& speed, int frame, int before, int after) {
  const int n = static_cast<int>(speed.size());
  const auto begin = speed.begin() + std::max(0, frame - kCutFrames);
  const auto lowest = std::min_element(begin, speed.begin() + std::min(n, frame + kCutFrames + 1));
  const auto at = lowest - speed.begin();
  const double left =
      *std::max_element(speed.begin() + std::min<std::ptrdiff_t>(before, at), lowest + 1);
  const double right =
      *std::max_element(lowest, speed.begin() + std::max<std::ptrdiff_t>(after, at) + 1);
  const double peak = std::min(left, right);
  const double asked = std::max(kMinDipSpeed, kMinDipFraction * peak);
  return std::abs((peak - speed[static_cast<std::size_t>(at)]) - asked) <= kMarginalDip * asked;
}

// The array's cuts against the capture's (leaf ends, the last frame
// included): every cut within kCutFrames of one of the other, or open in
// the capture's speed (see kCutFrames). Returns the cuts that differ.
int differing_cuts(const std::vector<int>& capture, const std::vector<int>& array,
                   const std::vector<double>& speed) {
  int differing = 0;
  std::size_t i = 0, j = 0;
  int last_capture = 0;  // the capture's cut before the open stretch
  while (i < capture.size() || j < array.size()) {
    if (i < capture.size() && j < array.size() && std::abs(capture[i] - array[j]) <= kCutFrames) {
      last_capture = capture[i];
      ++i, ++j;
      continue;
    }
    // An open stretch: the cuts of both up to the next pair that agrees.
    std::vector<int> only_capture, only_array;
    while (i < capture.size() || j < array.size()) {
      if (i < capture.size() && j < array.size() && std::abs(capture[i] - array[j]) <= kCutFrames)
        break;
      if (j >= array.size() || (i < capture.size() && capture[i] < array[j]))
        only_capture.push_back(capture[i++]);
      else
        only_array.push_back(array[j++]);
    }
    differing += static_cast<int>(std::max(only_capture.size(), only_array.size()));
    const int next = i < capture.size() ? capture[i] : static_cast<int>(speed.size()) - 1;
    if (only_capture.size() == only_array.size()) {
      for (std::size_t k = 0; k < only_capture.size(); ++k) {
        EXPECT_TRUE(equally_deep_minimum(speed, only_capture[k], only_array[k]))
            << "the array cuts after frame " << only_array[k] << ", the capture after "
            << only_capture[k];
        // Not every minimum is such an alternative: the capture's next cut,
        // past a dip the segmentation counts, is none.
        EXPECT_FALSE(equally_deep_minimum(speed, only_capture[k], next));
      }
    } else if (only_capture.size() + only_array.size() == 1) {
      const int extra = only_capture.empty() ? only_array[0] : only_capture[0];
      EXPECT_TRUE(marginal_dip(speed, extra, last_capture, next))
          << (only_capture.empty() ? "only the array" : "only the capture") << " cuts after frame "
          << extra;
    } else {
      ADD_FAILURE() << only_capture.size() << " cut(s) of the capture against " << only_array.size()
                    << " of the array after frame " << last_capture;
    }
    if (i < capture.size()) last_capture = capture[i];
  }
  return differing;
}

// The check of one capture (see kCutFrames). `checked`: whether its rig has
// the HumanML3D subset; `held`: whether the array gave the capture's leaves
// with every cut within kCutFrames.
void check_humanml3d_array(const fs::path& bvh, const fs::path& dir, bool& checked, bool& held) {
  checked = held = false;
  const nlohmann::json poses = run_json({"poses", "--space", "file", bvh.string()});
  const auto& joints = poses["joints"];
  const auto has = [&](const HumanMl3dJoints& names) {
    return std::all_of(names.begin(), names.end(), [&](const char* name) {
      return std::find(joints.begin(), joints.end(), name) != joints.end();
    });
  };
  if (!has(kCmuJoints) && !has(kBandaiJoints)) return;
  checked = true;
  const HumanMl3dJoints& subset = has(kCmuJoints) ? kCmuJoints : kBandaiJoints;
  std::vector<std::size_t> columns;
  for (const char* name : subset) {
    const auto found = std::find(joints.begin(), joints.end(), name);
    ASSERT_NE(found, joints.end()) << name;
    columns.push_back(static_cast<std::size_t>(found - joints.begin()));
  }
  std::vector<double> values;
  for (const auto& frame : poses["positions"])
    for (std::size_t j : columns)
      for (int axis = 0; axis < 3; ++axis) values.push_back(frame[j][axis].get<double>());
  const std::size_t frames = poses["positions"].size();
  const fs::path npy = dir / (bvh.stem().string() + ".npy");
  testing::write_bytes(npy, testing::npy_bytes("(" + std::to_string(frames) + ", 22, 3)", values));
  const double fps = 1.0 / poses["frame_time"].get<double>();
  char fps_text[32];
  std::snprintf(fps_text, sizeof fps_text, "%.9g", fps);
  const std::vector<std::string> options{"--skeleton", "humanml3d", "--fps", fps_text};

  const auto expected = leaf_ends(tree_nodes(bvh, dir / "bvh.tree.json"));
  const auto cuts = leaf_ends(tree_nodes(npy, dir / "npy.tree.json", options));
  const Poses capture = load_motion(bvh.string()).poses;
  const std::vector<double> speed = smoothed_body_speed(capture, make_body_model(capture));
  const int off = differing_cuts(expected, cuts, speed);
  held = off == 0;
  std::cout << "[ humanml3d  ] " << shared_name(bvh) << ": " << expected.size() << " leaves ("
            << cuts.size() << " from the array), " << off << " cut(s) more than " << kCutFrames
            << " frames from the BVH's\n";

  // Its comic draws the whole figure: every bone but the zero-length
  // ones, and a head disc (an SVG arc on each key pose's head).
  const fs::path svg = dir / (bvh.stem().string() + ".svg");
  const std::string panels = std::to_string(std::clamp<std::size_t>(cuts.size(), 1, 3));
  std::vector<std::string> comic{"comic", npy.string(), "-o", svg.string(), "--panels", panels};
  comic.insert(comic.end(), options.begin(), options.end());
  const auto drawn = testing::run_dyncomic(comic);
  ASSERT_EQ(drawn.exit_code, 0) << drawn.err;
  // The figure the comic draws: the body model of the array's poses.
  LoadOptions load;
  load.skeleton = "humanml3d";
  load.fps = fps;
  const Poses array_poses = load_motion(npy.string(), load).poses;
  const BodyModel body = make_body_model(array_poses);
  ASSERT_EQ(body.subjects.size(), 1u);
  const int head = body.subjects[0].head;
  ASSERT_GE(head, 0);
  EXPECT_EQ(array_poses.joint_names[static_cast<std::size_t>(head)], "head");
  // 21 links, less Bandai's zero-length spine2 -> spine3 (both its Chest)
  // and CMU's pelvis -> spine1 and spine3 -> collars (coincident joints).
  std::size_t zero_links = 0;
  for (std::size_t j = 1; j < 22; ++j) {
    const int parent = array_poses.parents[j];
    zero_links +=
        (array_poses.at(0, static_cast<int>(j)) - array_poses.at(0, parent)).norm() < 1e-9;
  }
  EXPECT_EQ(body.bones.size(), 21 - zero_links);
  EXPECT_LE(zero_links, 3u);
}

TEST(FormatInput, AHumanMl3dArrayOfACaptureCutsWhereTheCaptureDoes) {
  DYNCOMIC_REQUIRE_SHARED_DATA();
  const auto dir = temp_dir("humanml3d");
  std::vector<fs::path> motions;
  if (std::getenv("DYNCOMIC_HUMANML3D_ALL")) {
    motions = testing::shared_bvh_files();
  } else {
    for (const char* motion : kHumanMl3dMotions)
      motions.push_back(testing::shared_data_dir() / motion);
  }
  int checked = 0, held = 0;
  for (const fs::path& bvh : motions) {
    SCOPED_TRACE(shared_name(bvh));
    bool rig = false, ok = false;
    check_humanml3d_array(bvh, dir, rig, ok);
    checked += rig;
    held += ok;
  }
  EXPECT_GE(checked, 4);
  std::cout << "[ humanml3d  ] " << held << " of " << checked
            << " motions: the same leaves, every cut within " << kCutFrames << " frames\n";
  fs::remove_all(dir);
}

}  // namespace
}  // namespace dyncomic

namespace dyncomic {
namespace {

// What `poses --format json` writes reads back as the same motion: any
// program can hand dyncomic positions that way.
TEST(FormatInput, PosesJsonReadsBackAsTheMotionItCameFrom) {
  DYNCOMIC_REQUIRE_SHARED_DATA();
  const auto dir = temp_dir("poses-json");
  const fs::path bvh = testing::shared_data_dir() / "bandai-1/data/dataset-1_walk_normal_001.bvh";
  const fs::path json = dir / "walk.json";
  ASSERT_EQ(testing::run_dyncomic({"poses", bvh.string(), "-o", json.string()}).exit_code, 0);
  const nlohmann::json again = run_json({"poses", json.string()});
  const nlohmann::json original = nlohmann::json::parse(read_text(json));
  EXPECT_EQ(again["joints"], original["joints"]);
  EXPECT_EQ(again["parents"], original["parents"]);
  EXPECT_EQ(again["positions"], original["positions"]);
  EXPECT_EQ(again["frame_time"], original["frame_time"]);
  EXPECT_EQ(tree_nodes(json, dir / "json.tree.json"), tree_nodes(bvh, dir / "bvh.tree.json"));

  // Every second frame: twice the frame time.
  const fs::path every = dir / "every2.json";
  ASSERT_EQ(testing::run_dyncomic({"poses", bvh.string(), "--every", "2", "-o", every.string()})
                .exit_code,
            0);
  const nlohmann::json info = run_json({"info", "--json", every.string()});
  EXPECT_EQ(info["frames"], 98);
  EXPECT_NEAR(info["frame_time"].get<double>(), 2 * original["frame_time"].get<double>(), 1e-12);
  EXPECT_EQ(info["format"], "dyncomic poses JSON");
  fs::remove_all(dir);
}

TEST(FormatInput, InfoNamesTheFormatTheReaderAndTheAnimation) {
  const auto dir = temp_dir("info");
  const auto gltf = testing::write_gltf(dir, "two", true, true);
  const auto text = testing::run_dyncomic({"info", gltf.string(), "--animation", "Idle"});
  EXPECT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("format      glTF 2.0 (read by Assimp 5."), std::string::npos)
      << text.out;
  EXPECT_NE(text.out.find("animation   1 'Idle' of 2: 0 'Walk' 1 'Idle'\n"), std::string::npos)
      << text.out;
  const nlohmann::json json = run_json({"info", "--json", gltf.string()});
  EXPECT_EQ(json["animations"], nlohmann::json({"Walk", "Idle"}));
  EXPECT_EQ(json["animation"], "Walk");

  // Every command takes every format; a wrong option for the format is bad usage.
  for (const char* command : {"tree", "comic", "timebar"}) {
    std::vector<std::string> args{command, gltf.string()};
    if (std::string(command) != "tree") args.insert(args.end(), {"-o", (dir / "x.svg").string()});
    const auto result = testing::run_dyncomic(args);
    EXPECT_EQ(result.exit_code, 0) << command << ": " << result.err;
  }
  const auto wrong = testing::run_dyncomic({"info", gltf.string(), "--skeleton", "kit"});
  EXPECT_EQ(wrong.exit_code, 2);
  EXPECT_EQ(wrong.err,
            "dyncomic: --skeleton kit: glTF 2.0 files carry their skeleton; only .npy and .npz "
            "arrays need one\n");
  const auto missing = testing::run_dyncomic({"info", gltf.string(), "--animation", "Run"});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_EQ(missing.err,
            "dyncomic: --animation Run: the file holds 2 animations: 0 'Walk', 1 'Idle'\n");
  const auto format = testing::run_dyncomic({"info", gltf.string(), "--input-format", "obj"});
  EXPECT_EQ(format.exit_code, 2);
  // Standard input in the format named.
  const auto piped =
      testing::run_dyncomic({"info", "-", "--input-format", "npy", "--skeleton", "humanml3d"},
                            testing::npy_bytes("(4, 22, 3)", testing::chain_positions(4, 22)));
  EXPECT_EQ(piped.exit_code, 0) << piped.err;
  EXPECT_NE(piped.out.find("frames      4 at 20 fps"), std::string::npos) << piped.out;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace dyncomic
