// `dyncomic tree`, run as a user would.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/run_command.h"
#include "support/shared_data.h"

namespace dyncomic {
namespace {

using ::dyncomic::testing::run_dyncomic;
using ::dyncomic::testing::shared_data_dir;

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

// A scratch folder for one test, removed afterwards.
class TreeCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("dyncomic_tree_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

std::string motion(const char* name) { return (shared_data_dir() / name).string(); }

TEST_F(TreeCommand, PrintsASummary) {
  DYNCOMIC_REQUIRE_SHARED_DATA();
  const auto result = run_dyncomic({"tree", motion("cmu-131/131_01.bvh")});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("994 frames at 120 fps"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find(" leaves, "), std::string::npos);
  EXPECT_NE(result.out.find(" nodes, depth "), std::string::npos);
  EXPECT_NE(result.out.find("combining complexity of the merges: "), std::string::npos);
  EXPECT_NE(result.out.find("built in "), std::string::npos);
  EXPECT_TRUE(result.err.empty()) << result.err;
}

TEST_F(TreeCommand, WritesTheWholeTreeAsJson) {
  DYNCOMIC_REQUIRE_SHARED_DATA();
  const auto out = dir_ / "tree.json";
  const auto result = run_dyncomic(
      {"tree", motion("bandai-1/data/dataset-1_walk_normal_001.bvh"), "--json", out.string()});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const auto tree = nlohmann::ordered_json::parse(read_file(out));
  std::vector<std::string> keys;
  for (const auto& [key, value] : tree.items()) keys.push_back(key);
  EXPECT_EQ(keys, (std::vector<std::string>{"frame_count", "frame_time", "root", "nodes"}));
  EXPECT_EQ(tree["frame_count"], 195);
  EXPECT_NEAR(tree["frame_time"].get<double>(), 1.0 / 30, 1e-6);
  const auto& nodes = tree["nodes"];
  const int count = static_cast<int>(nodes.size());
  ASSERT_EQ(count % 2, 1);
  EXPECT_EQ(tree["root"], count - 1);
  const int leaves = (count + 1) / 2;
  for (int i = 0; i < count; ++i) {
    SCOPED_TRACE(i);
    const auto& node = nodes[i];
    std::vector<std::string> fields;
    for (const auto& [key, value] : node.items()) fields.push_back(key);
    EXPECT_EQ(fields, (std::vector<std::string>{"first", "last", "children", "complexity", "view",
                                                "trajectory_joints", "key_frames", "aspect"}));
    const int first = node["first"], last = node["last"];
    EXPECT_LE(first, last);
    if (i < leaves) {
      EXPECT_TRUE(node["children"].empty());
      EXPECT_TRUE(node["complexity"].is_null());
    } else {
      ASSERT_EQ(node["children"].size(), 2u);
      const auto& left = nodes[node["children"][0].get<int>()];
      const auto& right = nodes[node["children"][1].get<int>()];
      EXPECT_EQ(left["first"], first);
      EXPECT_EQ(right["last"], last);
      EXPECT_EQ(left["last"].get<int>() + 1, right["first"].get<int>());
      EXPECT_TRUE(node["complexity"].is_number());
    }
    ASSERT_EQ(node["view"].size(), 3u);
    const double x = node["view"][0], y = node["view"][1], z = node["view"][2];
    EXPECT_NEAR(x * x + y * y + z * z, 1.0, 1e-9);
    ASSERT_EQ(node["trajectory_joints"].size(), 2u);
    EXPECT_TRUE(node["trajectory_joints"][0].is_string());
    EXPECT_FALSE(node["key_frames"].empty());
    for (int k : node["key_frames"]) {
      EXPECT_GE(k, first);
      EXPECT_LE(k, last);
    }
    EXPECT_GT(node["aspect"].get<double>(), 0.0);
  }
  EXPECT_EQ(nodes[count - 1]["first"], 0);
  EXPECT_EQ(nodes[count - 1]["last"], 194);
}

TEST_F(TreeCommand, SameInputSameBytes) {
  DYNCOMIC_REQUIRE_SHARED_DATA();
  const auto a = dir_ / "a.json", b = dir_ / "b.json";
  for (const auto& out : {a, b}) {
    const auto result = run_dyncomic({"tree", motion("cmu-cc/005_02.bvh"), "--json", out.string()});
    ASSERT_EQ(result.exit_code, 0) << result.err;
  }
  const std::string first = read_file(a);
  EXPECT_GT(first.size(), 1000u);
  EXPECT_EQ(first, read_file(b));
}

TEST_F(TreeCommand, EveryThreadCountGivesTheSameBytes) {
  DYNCOMIC_REQUIRE_SHARED_DATA();
  std::string serial;
  for (const char* jobs : {"1", "2", "5", "0"}) {
    SCOPED_TRACE(jobs);
    const auto result =
        run_dyncomic({"tree", motion("cmu-cc/005_02.bvh"), "--json", "-", "-j", jobs});
    ASSERT_EQ(result.exit_code, 0) << result.err;
    if (serial.empty()) serial = result.out;
    EXPECT_EQ(result.out, serial);
  }
  EXPECT_GT(serial.size(), 1000u);
  const auto negative = run_dyncomic({"tree", motion("cmu-cc/005_02.bvh"), "--jobs", "-1"});
  EXPECT_EQ(negative.exit_code, 2);
  EXPECT_NE(negative.err.find("--jobs"), std::string::npos) << negative.err;
}

TEST_F(TreeCommand, JsonToStandardOutputMovesTheSummaryToStandardError) {
  DYNCOMIC_REQUIRE_SHARED_DATA();
  const auto result =
      run_dyncomic({"tree", motion("bandai-1/data/dataset-1_bow_normal_001.bvh"), "--json", "-"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const auto tree = nlohmann::json::parse(result.out);
  EXPECT_EQ(tree["frame_count"], 138);
  EXPECT_NE(result.err.find(" leaves, "), std::string::npos);
}

TEST_F(TreeCommand, ScenesAddEveryNodesPictureInPictureUnits) {
  DYNCOMIC_REQUIRE_SHARED_DATA();
  const auto result = run_dyncomic(
      {"tree", motion("bandai-1/data/dataset-1_bow_normal_001.bvh"), "--json", "-", "--scenes"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const auto tree = nlohmann::json::parse(result.out);
  for (const auto& node : tree["nodes"]) {
    const auto& scene = node["scene"];
    ASSERT_TRUE(scene.is_object());
    // Its aspect is the node's (docs/scene-format.md: size in picture units).
    EXPECT_NEAR(scene["size"][0].get<double>() / scene["size"][1].get<double>(),
                node["aspect"].get<double>(), 1e-12);
    ASSERT_EQ(scene["subjects"].size(), 1u);
    EXPECT_EQ(scene["subjects"][0]["key_poses"].size(), node["key_frames"].size());
    // The two trajectories are the node's.
    std::vector<std::string> joints;
    for (const auto& t : scene["subjects"][0]["trajectories"]) joints.push_back(t["joint"]);
    EXPECT_EQ(joints, node["trajectory_joints"].get<std::vector<std::string>>());
  }
  // Without --scenes no node has one; --scenes needs --json.
  const auto plain =
      run_dyncomic({"tree", motion("bandai-1/data/dataset-1_bow_normal_001.bvh"), "--json", "-"});
  EXPECT_FALSE(nlohmann::json::parse(plain.out)["nodes"][0].contains("scene"));
  const auto alone =
      run_dyncomic({"tree", motion("bandai-1/data/dataset-1_bow_normal_001.bvh"), "--scenes"});
  EXPECT_EQ(alone.exit_code, 2);
}

TEST_F(TreeCommand, ReadsStandardInput) {
  DYNCOMIC_REQUIRE_SHARED_DATA();
  const auto result = run_dyncomic({"tree", "-", "--json", "-"},
                                   read_file(motion("bandai-1/data/dataset-1_bow_normal_001.bvh")));
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(nlohmann::json::parse(result.out)["frame_count"], 138);
}

TEST_F(TreeCommand, FramesSelectsAPartRenumberedFromZero) {
  DYNCOMIC_REQUIRE_SHARED_DATA();
  const auto result =
      run_dyncomic({"tree", motion("cmu-131/131_02.bvh"), "--frames", "100:399", "--json", "-"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const auto tree = nlohmann::json::parse(result.out);
  EXPECT_EQ(tree["frame_count"], 300);
  EXPECT_EQ(tree["nodes"].back()["last"], 299);
}

TEST_F(TreeCommand, AZUpFileGivesTheTreeOfItsYUpOriginal) {
  DYNCOMIC_REQUIRE_SHARED_DATA();
  // zup/131_02_zup.bvh is cmu-131/131_02.bvh turned z-up; detected or with
  // --up z it is the same motion, so the same tree (up to rounding).
  auto tree_of = [](const std::vector<std::string>& args) {
    const auto result = run_dyncomic(args);
    EXPECT_EQ(result.exit_code, 0) << result.err;
    return nlohmann::json::parse(result.out);
  };
  const auto original = tree_of({"tree", motion("cmu-131/131_02.bvh"), "--json", "-"});
  const auto detected = tree_of({"tree", motion("zup/131_02_zup.bvh"), "--json", "-"});
  const auto told = tree_of({"tree", motion("zup/131_02_zup.bvh"), "--up", "z", "--json", "-"});
  EXPECT_EQ(detected, told);
  ASSERT_EQ(original["nodes"].size(), detected["nodes"].size());
  for (std::size_t i = 0; i < original["nodes"].size(); ++i) {
    const auto& a = original["nodes"][i];
    const auto& b = detected["nodes"][i];
    for (const char* field : {"first", "last", "children", "trajectory_joints", "key_frames"})
      EXPECT_EQ(a[field], b[field]) << i << " " << field;
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(a["view"][k].get<double>(), b["view"][k].get<double>(), 1e-6);
  }
}

TEST_F(TreeCommand, BadInputAndBadUsage) {
  DYNCOMIC_REQUIRE_SHARED_DATA();
  {
    const auto result = run_dyncomic({"tree", (dir_ / "missing.bvh").string()});
    EXPECT_EQ(result.exit_code, 1);
    EXPECT_EQ(result.err, (dir_ / "missing.bvh").string() + ": cannot open the motion file\n");
  }
  {
    const auto bad = dir_ / "bad.bvh";
    std::ofstream(bad) << "HIERARCHY\nROOT a\n{\n  OFFSET 0 0 0\n  CHANNELS 3 Xposition Yposition "
                          "Zposition\n}\nMOTION\nFrames: 2\nFrame Time: 0.1\n0 0 0\n1 1\n";
    const auto out = dir_ / "out.json";
    const auto result = run_dyncomic({"tree", bad.string(), "--json", out.string()});
    EXPECT_EQ(result.exit_code, 1);
    EXPECT_EQ(result.err.rfind(bad.string() + ":11: ", 0), 0u) << result.err;
    EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1);
    EXPECT_FALSE(std::filesystem::exists(out));
  }
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"tree", motion("cmu-131/131_01.bvh"), "--frames", "9:3"},
        std::vector<std::string>{"tree", motion("cmu-131/131_01.bvh"), "--up", "q"},
        std::vector<std::string>{"tree"}}) {
    const auto result = run_dyncomic(args);
    EXPECT_EQ(result.exit_code, 2) << result.err;
  }
  {
    const auto result = run_dyncomic(
        {"tree", motion("cmu-131/131_01.bvh"), "--json", (dir_ / "no/such/dir/x.json").string()});
    EXPECT_EQ(result.exit_code, 1);
    EXPECT_NE(result.err.find("x.json"), std::string::npos);
  }
}

TEST_F(TreeCommand, HelpExplainsTheOutput) {
  const auto result = run_dyncomic({"tree", "--help"});
  EXPECT_EQ(result.exit_code, 0);
  for (const char* word : {"--json", "--frames", "--up", "trajectory_joints", "key_frames",
                           "complexity", "byte for byte"})
    EXPECT_NE(result.out.find(word), std::string::npos) << word;
}

}  // namespace
}  // namespace dyncomic
