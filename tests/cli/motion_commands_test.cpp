// `dyncomic info` and `dyncomic poses` on real data, and the command line's
// conventions (help, version, exit codes).
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/run_command.h"
#include "support/shared_data.h"

namespace dyncomic {
namespace {

using nlohmann::json;
using testing::run_dyncomic;

const std::string kExample = testing::example_motion().string();

TEST(InfoCommand, DescribesTheShippedExample) {
  const auto result = run_dyncomic({"info", "--json", kExample});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const auto info = json::parse(result.out);
  EXPECT_EQ(info["frames"], 780);
  EXPECT_DOUBLE_EQ(info["frame_time"].get<double>(), 0.0166667);
  EXPECT_NEAR(info["duration_s"].get<double>(), 13.0, 1e-3);
  EXPECT_EQ(info["joints"], 21);
  EXPECT_EQ(info["end_sites"], 5);
  EXPECT_EQ(info["subjects"], 1);
  EXPECT_EQ(info["up_axis"], "y");
  EXPECT_NEAR(info["height"].get<double>(), 172, 8);
  EXPECT_EQ(info["unit_guess"], "cm");

  const auto text = run_dyncomic({"info", kExample});
  EXPECT_EQ(text.exit_code, 0);
  EXPECT_NE(text.out.find("up axis     y (detected)"), std::string::npos) << text.out;
}

// Every BVH under ../shared/data reads; zup/* is z-up, everything else y-up
// (cmu-cc included: a z-up rest pose under a y-up motion).
TEST(InfoCommand, ReadsEveryRealFileAndFindsItsUpAxis) {
  DYNCOMIC_REQUIRE_SHARED_DATA();
  const auto files = testing::shared_bvh_files();
  ASSERT_GE(files.size(), 180u);
  for (const auto& path : files) {
    SCOPED_TRACE(path.string());
    const auto result = run_dyncomic({"info", "--json", path.string()});
    ASSERT_EQ(result.exit_code, 0) << result.err;
    EXPECT_EQ(result.err, "");
    const auto info = json::parse(result.out);
    const bool zup = path.parent_path().filename() == "zup";
    EXPECT_EQ(info["up_axis"], zup ? "z" : "y");
    for (const char* key : {"frames", "frame_time", "duration_s", "joints", "end_sites", "height"})
      EXPECT_TRUE(info.contains(key)) << key;
    EXPECT_GT(info["height"].get<double>(), 0);
  }
}

TEST(InfoCommand, TheUpOverrideWins) {
  const auto result = run_dyncomic({"info", "--json", "--up", "z", kExample});
  ASSERT_EQ(result.exit_code, 0);
  const auto info = json::parse(result.out);
  EXPECT_EQ(info["up_axis"], "z");
  EXPECT_EQ(info["up_axis_source"], "option");
}

std::filesystem::path find_source(const std::string& name) {
  for (const auto& path : testing::shared_bvh_files())
    if (path.filename() == name) return path;
  return {};
}

TEST(PosesCommand, FileSpaceMatchesEveryReference) {
  DYNCOMIC_REQUIRE_SHARED_DATA();
  for (const auto& entry :
       std::filesystem::directory_iterator(testing::shared_data_dir() / "reference")) {
    SCOPED_TRACE(entry.path().filename().string());
    const auto reference = json::parse(std::ifstream(entry.path()));
    const auto source = find_source(reference["source"]);
    const auto result = run_dyncomic({"poses", source.string(), "--space", "file"});
    ASSERT_EQ(result.exit_code, 0) << result.err;
    const auto poses = json::parse(result.out);
    const double height =
        json::parse(run_dyncomic({"info", "--json", source.string()}).out)["height"];
    EXPECT_EQ(poses["joints"], reference["joints"]);
    ASSERT_EQ(poses["frames"].size(), reference["frame_count"].get<std::size_t>());
    double worst = 0;
    for (std::size_t i = 0; i < reference["frames"].size(); ++i) {
      const int frame = reference["frames"][i];
      EXPECT_EQ(poses["frames"][frame], frame);
      for (std::size_t j = 0; j < reference["joints"].size(); ++j)
        for (int a = 0; a < 3; ++a)
          worst = std::max(worst, std::abs(poses["positions"][frame][j][a].get<double>() -
                                           reference["positions"][i][j][a].get<double>()));
    }
    EXPECT_LT(worst, 1e-4 * height);
  }
}

TEST(PosesCommand, SelectsFramesAndWritesCsv) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("dyncomic-poses-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto out = (dir / "walk.csv").string();
  const auto result = run_dyncomic({"poses", kExample, "--frames", "100:130", "--every", "10",
                                    "--space", "normalized", "-o", out});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  std::ifstream csv(out);
  std::vector<std::string> lines;
  for (std::string line; std::getline(csv, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), 5u);  // header + frames 100, 110, 120, 130
  EXPECT_EQ(lines[0].rfind("frame,time,Hips.x,Hips.y,Hips.z,Spine.x", 0), 0u);
  EXPECT_NE(lines[0].find(",Head_end.x,Head_end.y,Head_end.z,"), std::string::npos);
  EXPECT_EQ(lines[1].rfind("100,1.66667", 0), 0u) << lines[1];
  EXPECT_EQ(lines[4].rfind("130,", 0), 0u);
  // 1 + 26 joints × 3 columns after frame and time.
  EXPECT_EQ(std::count(lines[2].begin(), lines[2].end(), ','), 1 + 26 * 3);

  const auto json_result =
      run_dyncomic({"poses", kExample, "--frames", "5:6", "--space", "normalized"});
  const auto poses = json::parse(json_result.out);
  EXPECT_EQ(poses["frames"], json::array({5, 6}));
  EXPECT_EQ(poses["up_axis"], "y");
  EXPECT_EQ(poses["positions"][0].size(), 26u);
  std::filesystem::remove_all(dir);
}

TEST(PosesCommand, ReadsStandardInput) {
  std::ifstream file(kExample);
  const std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  const auto result = run_dyncomic({"poses", "-", "--frames", "0:0"}, text);
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(json::parse(result.out)["source"], "-");
}

TEST(CommandLine, BadUsageExitsTwo) {
  struct Case {
    std::vector<std::string> args;
    std::string message;
  } cases[] = {
      {{}, "A subcommand is required"},
      {{"frobnicate"}, "frobnicate"},
      {{"info"}, "MOTION is required"},
      {{"info", kExample, "--bogus"}, "--bogus"},
      {{"poses", kExample, "--frames", "9:3"}, "--frames 9:3: the first frame is after the last"},
      {{"poses", kExample, "--frames", "0:5000"}, "the motion has frames 0:779"},
      {{"poses", kExample, "--frames", "abc"}, "--frames expects A:B"},
      {{"poses", kExample, "--every", "0"}, "--every"},
      {{"poses", kExample, "--space", "world"}, "--space"},
      {{"info", kExample, "--up", "w"}, "--up expects y, z, x, -y, -z or -x, got 'w'"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.message);
    const auto result = run_dyncomic(c.args);
    EXPECT_EQ(result.exit_code, 2);
    EXPECT_NE(result.err.find(c.message), std::string::npos) << result.err;
  }
}

TEST(CommandLine, HelpAndVersion) {
  const auto help = run_dyncomic({"--help"});
  EXPECT_EQ(help.exit_code, 0);
  for (const char* command : {"info", "poses", "tree", "comic", "timebar", "demo"})
    EXPECT_NE(help.out.find(command), std::string::npos) << command;
  for (const char* command : {"info", "poses"}) {
    const auto sub = run_dyncomic({command, "--help"});
    EXPECT_EQ(sub.exit_code, 0);
    EXPECT_NE(sub.out.find("MOTION"), std::string::npos);
  }
  const auto version = run_dyncomic({"--version"});
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_EQ(version.out.rfind("dyncomic ", 0), 0u);
}

// A degenerate but valid motion (one joint, no bones) goes through every
// stage: one leaf, one panel.
TEST(CommandLine, ALoneJointMakesAOnePanelComic) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("dyncomic-lone-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto path = (dir / "one.bvh").string();
  std::ofstream(path)
      << "HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\nCHANNELS 3 Xposition Yposition Zposition\n}\n"
         "MOTION\nFrames: 3\nFrame Time: 0.1\n0 0 0\n1 0 0\n2 0 0\n";
  EXPECT_EQ(run_dyncomic({"info", path}).exit_code, 0);
  const auto tree = run_dyncomic({"tree", path});
  EXPECT_EQ(tree.exit_code, 0) << tree.err;
  EXPECT_NE(tree.out.find("1 leaf, 1 node"), std::string::npos) << tree.out;
  const auto comic = run_dyncomic({"comic", path, "-o", (dir / "one.pdf").string()});
  EXPECT_EQ(comic.exit_code, 0) << comic.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "one.pdf"));
  std::filesystem::remove_all(dir);
}

TEST(CommandLine, AMissingFileIsBadInput) {
  const auto result = run_dyncomic({"info", "/nonexistent/walk.bvh"});
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_EQ(result.err, "/nonexistent/walk.bvh: cannot open the motion file\n");
}

}  // namespace
}  // namespace dyncomic
