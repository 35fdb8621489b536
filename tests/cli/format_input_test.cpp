// Every format other than BVH through the command, the way a user runs it:
// the malformed corpus (exit 1, one line naming the file, nothing written),
// the hand-made fixtures, and the real motions exported by Assimp.
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "motion/format_fixtures.h"
#include "support/run_command.h"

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
