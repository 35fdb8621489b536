// Every malformed-input case through the command: exit code 1, one line on
// stderr naming the file and line, nothing on stdout, no output file.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "motion/malformed_cases.h"
#include "support/run_command.h"

namespace dyncomic {
namespace {

std::filesystem::path temp_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("dyncomic-test-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

void write_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

TEST(MalformedInput, EachCaseExitsOneWithAOneLineMessageNamingFileAndLine) {
  const auto dir = temp_dir("malformed");
  const auto cases = testing::malformed_cases();
  ASSERT_GE(cases.size(), 25u);
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const auto path = dir / (std::string(c.name) + ".bvh");
    write_file(path, c.text);
    std::string location = path.string() + ":" + std::to_string(c.line);
    if (c.column > 0) location += ":" + std::to_string(c.column);
    const std::string remedy = c.remedy_field.empty() ? "" : " (--" + c.remedy_field + ")";
    const auto expected = location + ": " + c.message + remedy + "\n";
    for (const std::vector<std::string>& args :
         {std::vector<std::string>{"info", path.string()},
          std::vector<std::string>{"poses", path.string(), "-o", (dir / "out.json").string()}}) {
      const auto result = testing::run_dyncomic(args);
      EXPECT_EQ(result.exit_code, 1) << args[0];
      EXPECT_EQ(result.err, expected) << args[0];
      EXPECT_EQ(result.out, "");
      EXPECT_FALSE(std::filesystem::exists(dir / "out.json"));
    }
  }
  std::filesystem::remove_all(dir);
}

// What at least two of Assimp, Blender and three.js load: read, with one
// warning line on stderr, the declared frames kept.
TEST(MalformedInput, EachVariantOtherReadersAcceptIsReadWithOneWarning) {
  const auto dir = temp_dir("variants");
  for (const auto& c : testing::bvh_variant_cases()) {
    SCOPED_TRACE(c.name);
    const auto path = dir / (std::string(c.name) + ".bvh");
    write_file(path, c.text);
    std::vector<std::string> args{"info", "--json", path.string()};
    if (c.fps > 0) args.insert(args.end(), {"--fps", std::to_string(static_cast<int>(c.fps))});
    const auto result = testing::run_dyncomic(args);
    EXPECT_EQ(result.exit_code, 0);
    EXPECT_EQ(result.err, path.string() + ":" + c.warning + "\n");
    EXPECT_NE(result.out.find("\"frames\": " + std::to_string(c.frames) + ","), std::string::npos)
        << result.out;
  }
  std::filesystem::remove_all(dir);
}

// Frames: 0, as rigging tools export a rest pose: `info` describes the
// skeleton, commands that need frames say there are none.
TEST(MalformedInput, ASkeletonOnlyFileIsDescribedAndHasNoFramesToDraw) {
  const auto dir = temp_dir("skeleton");
  const auto path = dir / "rest.bvh";
  write_file(path, testing::kSkeletonOnlyBvh);
  const auto info = testing::run_dyncomic({"info", path.string()});
  EXPECT_EQ(info.exit_code, 0) << info.err;
  EXPECT_NE(info.out.find("frames      0: a skeleton only"), std::string::npos) << info.out;
  EXPECT_NE(info.out.find("joints      2 (+ 1 end sites)"), std::string::npos) << info.out;
  for (const char* command : {"poses", "tree", "comic", "timebar"}) {
    std::vector<std::string> args{command, path.string()};
    if (std::string(command) == "comic" || std::string(command) == "timebar")
      args.insert(args.end(), {"-o", (dir / "out.pdf").string()});
    const auto result = testing::run_dyncomic(args);
    EXPECT_EQ(result.exit_code, 1) << command;
    EXPECT_EQ(result.err,
              path.string() + ":17: the motion has no frames (the file holds a skeleton only)\n")
        << command;
  }
  std::filesystem::remove_all(dir);
}

TEST(MalformedInput, AFrameTimeOfZeroNeedsAFrameRate) {
  const auto dir = temp_dir("zero");
  const auto path = dir / "zero.bvh";
  write_file(path, testing::valid_with("Frame Time: 0.033333", "Frame Time: 0"));
  const auto without = testing::run_dyncomic({"info", path.string()});
  EXPECT_EQ(without.exit_code, 1);
  EXPECT_EQ(without.err, path.string() +
                             ":18:13: frame time must be positive, found '0'; give the frame "
                             "rate to read the file anyway (--fps)\n");
  const auto with = testing::run_dyncomic({"info", "--json", "--fps", "24", path.string()});
  EXPECT_EQ(with.exit_code, 0);
  EXPECT_NE(with.out.find("\"fps\": 24.0"), std::string::npos) << with.out;
  std::filesystem::remove_all(dir);
}

TEST(MalformedInput, AFailedRunLeavesAnExistingOutputUntouched) {
  const auto dir = temp_dir("clobber");
  write_file(dir / "bad.bvh", testing::valid_with("Frames: 2", "Frames: x"));
  write_file(dir / "out.csv", "precious\n");
  const auto result = testing::run_dyncomic(
      {"poses", (dir / "bad.bvh").string(), "-o", (dir / "out.csv").string()});
  EXPECT_EQ(result.exit_code, 1);
  std::ifstream kept(dir / "out.csv");
  std::string content((std::istreambuf_iterator<char>(kept)), std::istreambuf_iterator<char>());
  EXPECT_EQ(content, "precious\n");
  // Nothing else is left behind (no temporary file).
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir),
                          std::filesystem::directory_iterator()),
            2);
  std::filesystem::remove_all(dir);
}

TEST(MalformedInput, ATruncatedFileKeepsItsFramesAndWarns) {
  const auto dir = temp_dir("truncated");
  const auto path = dir / "short.bvh";
  write_file(path, testing::valid_with("Frames: 2", "Frames: 40"));
  const auto result = testing::run_dyncomic({"info", "--json", path.string()});
  EXPECT_EQ(result.exit_code, 0);
  EXPECT_EQ(result.err,
            path.string() +
                ":20: warning: the file ends after 2 of the 40 frames declared; keeping "
                "the complete frames\n");
  EXPECT_NE(result.out.find("\"frames\": 2"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(MalformedInput, DeepNestingAndLyingCountsNeitherCrashNorAllocate) {
  const auto dir = temp_dir("absurd");
  std::string deep =
      "HIERARCHY\nROOT J0\n{\nOFFSET 0 0 0\nCHANNELS 3 Xposition Yposition Zposition\n";
  for (int i = 1; i < 200000; ++i) deep += "JOINT J" + std::to_string(i) + "\n{\nOFFSET 0 1 0\n";
  for (int i = 0; i < 200000; ++i) deep += "}\n";
  deep += "MOTION\nFrames: 1\nFrame Time: 1\n1 2 3\n";
  write_file(dir / "deep.bvh", deep);
  const auto nested = testing::run_dyncomic({"info", (dir / "deep.bvh").string()}, "", 120);
  // Refused at the joint past the limit (docs/limits.md), located.
  EXPECT_EQ(nested.exit_code, 1) << nested.err;
  EXPECT_NE(nested.err.find("deep.bvh:3075:6: more than 1024 joints"), std::string::npos)
      << nested.err;

  // Two billion declared frames of a skeleton without channels: a frame is
  // an empty line, and the file holds none (a fuzzed 70-byte file with 55
  // million took 1.3 GB and 80 s before).
  std::string empty_frames =
      "HIERARCHY\nROOT R\n{\n OFFSET 0 0 0\n CHANNELS 0\n End Site\n {\n OFFSET 0 1 0\n }\n}\n"
      "MOTION\nFrames: 2000000000\nFrame Time: 0.01\n";
  write_file(dir / "lying.bvh", empty_frames);
  const auto lying = testing::run_dyncomic(
      {"poses", (dir / "lying.bvh").string(), "-o", (dir / "out.json").string()}, "", 60);
  EXPECT_EQ(lying.exit_code, 1);
  EXPECT_NE(lying.err.find("lying.bvh:12: the motion has no frames"), std::string::npos)
      << lying.err;
  const auto described = testing::run_dyncomic({"info", (dir / "lying.bvh").string()}, "", 60);
  EXPECT_EQ(described.exit_code, 0) << described.err;
  EXPECT_NE(described.err.find("lying.bvh:12: warning: the file ends after 0 of the 2000000000 "
                               "frames declared (no channels: a frame is an empty line)"),
            std::string::npos)
      << described.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out.json"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace dyncomic
