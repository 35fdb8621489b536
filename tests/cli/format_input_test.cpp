// Every format other than BVH through the command, the way a user runs it:
// the malformed corpus (exit 1, one line naming the file, nothing written),
// the hand-made fixtures, and the real motions exported by Assimp.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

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
  for (const auto& node : nlohmann::json::parse(read_text(json))["nodes"]) {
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
