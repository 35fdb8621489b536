// Every format other than BVH through the command, the way a user runs it:
// the malformed corpus (exit 1, one line naming the file, nothing written),
// the hand-made fixtures, and the real motions exported by Assimp.
#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "dyncomic/motion/load.h"
#include "dyncomic/snapshot/body_model.h"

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
  double max_error = 0;  // × body height, over every frame and joint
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
  for (std::size_t f = 0; f < std::min(a.size(), b.size()); ++f) {
    for (std::size_t j = 0; j < names.size(); ++j) {
      double squared = 0;
      for (int axis = 0; axis < 3; ++axis) {
        const double d = a[f][j][axis].get<double>() - b[f][j][axis].get<double>();
        squared += d * d;
      }
      comparison.max_error = std::max(comparison.max_error, std::sqrt(squared) / height);
    }
  }
  return comparison;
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
// channels per joint and helper root, and both z-up copies.
// bench/motion/round_trip.sh runs every file.
constexpr const char* kRoundTripMotions[] = {
    "cmu-131/131_01.bvh",
    "cmu-cc/002_01.bvh",
    "bandai-1/data/dataset-1_walk_normal_001.bvh",
    "zup/131_02_zup.bvh",
    "zup/dataset-1_run_normal_001_zup.bvh",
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
      EXPECT_LT(comparison.max_error, 1e-4);
      std::cout << "[ round trip ] " << relative << " " << e.format << ": max error "
                << comparison.max_error << " x body height\n";
      // The FBX keys are a second apart (see fbx_ready_bvh): its tree is the
      // BVH's at that frame rate.
      const bool fbx = std::string(e.format) == "fbxa";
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
// array of that capture would hold.
struct JointSubset {
  const char* motion;
  std::array<const char*, 22> joints;
  // Cuts that may fall more than 3 frames from the capture's: Bandai's
  // 22-joint body is HumanML3D's; CMU's has hands, fingers and thumbs the
  // array lacks, which move one of 13 cuts of 131_03 by 32 frames (0.27 s).
  int cuts_off = 0;
};
const JointSubset kHumanMl3dSubsets[] = {
    {"cmu-131/131_03.bvh",
     {"Hips",      "LeftHip",    "RightHip",    "lowerback", "LeftKnee",     "RightKnee",
      "Chest",     "LeftAnkle",  "RightAnkle",  "Chest2",    "LeftToe",      "RightToe",
      "Neck",      "LeftCollar", "RightCollar", "Head",      "LeftShoulder", "RightShoulder",
      "LeftElbow", "RightElbow", "LeftWrist",   "RightWrist"},
     1},
    {"bandai-1/data/dataset-1_walk_normal_001.bvh",
     {"Hips",       "UpperLeg_L", "UpperLeg_R", "Spine", "LowerLeg_L", "LowerLeg_R",
      "Chest",      "Foot_L",     "Foot_R",     "Chest", "Toes_L",     "Toes_R",
      "Neck",       "Shoulder_L", "Shoulder_R", "Head",  "UpperArm_L", "UpperArm_R",
      "LowerArm_L", "LowerArm_R", "Hand_L",     "Hand_R"}},
    {"bandai-1/data/dataset-1_dance-short_normal_001.bvh",
     {"Hips",       "UpperLeg_L", "UpperLeg_R", "Spine", "LowerLeg_L", "LowerLeg_R",
      "Chest",      "Foot_L",     "Foot_R",     "Chest", "Toes_L",     "Toes_R",
      "Neck",       "Shoulder_L", "Shoulder_R", "Head",  "UpperArm_L", "UpperArm_R",
      "LowerArm_L", "LowerArm_R", "Hand_L",     "Hand_R"}},
};

// The last frame of every leaf of a tree, in order.
std::vector<int> leaf_ends(const std::vector<std::array<int, 4>>& nodes) {
  std::vector<int> ends;
  for (const auto& node : nodes)
    if (node[2] < 0) ends.push_back(node[1]);
  std::sort(ends.begin(), ends.end());
  return ends;
}

TEST(FormatInput, AHumanMl3dArrayOfACaptureCutsWhereTheCaptureDoes) {
  DYNCOMIC_REQUIRE_SHARED_DATA();
  const auto dir = temp_dir("humanml3d");
  for (const JointSubset& subset : kHumanMl3dSubsets) {
    SCOPED_TRACE(subset.motion);
    const fs::path bvh = testing::shared_data_dir() / subset.motion;
    const nlohmann::json poses = run_json({"poses", "--space", "file", bvh.string()});
    std::vector<std::size_t> columns;
    for (const char* name : subset.joints) {
      const auto& joints = poses["joints"];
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
    testing::write_bytes(npy,
                         testing::npy_bytes("(" + std::to_string(frames) + ", 22, 3)", values));
    const double fps = 1.0 / poses["frame_time"].get<double>();
    char fps_text[32];
    std::snprintf(fps_text, sizeof fps_text, "%.9g", fps);
    const std::vector<std::string> options{"--skeleton", "humanml3d", "--fps", fps_text};

    const auto expected = leaf_ends(tree_nodes(bvh, dir / "bvh.tree.json"));
    const auto cuts = leaf_ends(tree_nodes(npy, dir / "npy.tree.json", options));
    ASSERT_EQ(cuts.size(), expected.size());
    int worst = 0, off = 0;
    for (std::size_t i = 0; i < cuts.size(); ++i) {
      worst = std::max(worst, std::abs(cuts[i] - expected[i]));
      off += std::abs(cuts[i] - expected[i]) > 3;
    }
    EXPECT_LE(off, subset.cuts_off);
    std::cout << "[ humanml3d  ] " << subset.motion << ": " << cuts.size() << " leaves, " << off
              << " cut(s) more than 3 frames from the BVH's (at most " << worst << ")\n";

    // Its comic draws the whole figure: every bone but the zero-length
    // ones, and a head disc (an SVG arc on each key pose's head).
    const fs::path svg = dir / (bvh.stem().string() + ".svg");
    std::vector<std::string> comic{"comic", npy.string(), "-o", svg.string(), "--panels", "3"};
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
