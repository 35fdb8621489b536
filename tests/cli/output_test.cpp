// Where a command's output may go: never onto its own input, never replacing
// a device or a FIFO, always whole or not at all.
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <sys/stat.h>
#include <thread>
#include <unistd.h>

#include <gtest/gtest.h>

#include "support/run_command.h"
#include "support/shared_data.h"

namespace dyncomic {
namespace {

namespace fs = std::filesystem;

const std::string kExample = testing::example_motion().string();

fs::path temp_dir(const std::string& name) {
  const auto dir = fs::temp_directory_path() /
                   ("dyncomic-test-output-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(Output, OntoTheInputMotionIsRefusedAndTheMotionKept) {
  const auto dir = temp_dir("input");
  const fs::path motion = dir / "walk.bvh";
  fs::copy_file(kExample, motion);
  const std::string original = read_file(motion);
  fs::create_hard_link(motion, dir / "hard.bvh");
  fs::create_symlink(motion, dir / "link.bvh");
  // Every spelling of the same file: the name itself, a detour, a hard link, a symbolic link.
  for (const fs::path& output :
       {motion, dir / "." / "walk.bvh", dir / "hard.bvh", dir / "link.bvh"}) {
    SCOPED_TRACE(output.string());
    const auto result =
        testing::run_dyncomic({"comic", motion.string(), "-o", output.string(), "--format", "pdf"});
    EXPECT_EQ(result.exit_code, 2);
    EXPECT_EQ(result.err, "dyncomic: -o " + output.string() + ": that is the input " +
                              motion.string() +
                              ", which writing would destroy; choose another "
                              "output file\n");
    EXPECT_EQ(read_file(motion), original);
  }
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"comic", motion.string(), "--plan", motion.string()},
        std::vector<std::string>{"timebar", motion.string(), "-o", motion.string(), "--format",
                                 "svg"},
        std::vector<std::string>{"poses", motion.string(), "-o", motion.string()},
        std::vector<std::string>{"tree", motion.string(), "--json", motion.string()}}) {
    SCOPED_TRACE(args[0]);
    const auto result = testing::run_dyncomic(args);
    EXPECT_EQ(result.exit_code, 2) << result.err;
    EXPECT_NE(result.err.find("which writing would destroy"), std::string::npos) << result.err;
    EXPECT_EQ(read_file(motion), original);
  }
  // Nothing left behind beside it.
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 3);
  fs::remove_all(dir);
}

TEST(Output, PlanAndDrawingCannotShareAFile) {
  const auto dir = temp_dir("both");
  const std::string out = (dir / "out.pdf").string();
  auto result = testing::run_dyncomic({"comic", kExample, "-o", out, "--plan", out});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_EQ(result.err,
            "dyncomic: -o " + out + " and --plan " + out + " are one file: give each its own\n");
  EXPECT_FALSE(fs::exists(out));
  result = testing::run_dyncomic({"comic", kExample, "-o", "-", "--plan", "-", "--format", "svg"});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_EQ(result.err,
            "dyncomic: -o - and --plan -: only one of them can go to standard output\n");
  fs::remove_all(dir);
}

TEST(Output, ADeviceIsWrittenInPlaceNeverReplaced) {
  struct stat before {};
  ASSERT_EQ(::stat("/dev/null", &before), 0);
  const auto result = testing::run_dyncomic({"demo", "-o", "/dev/null", "--format", "pdf"});
  EXPECT_EQ(result.exit_code, 0) << result.err;
  struct stat after {};
  ASSERT_EQ(::stat("/dev/null", &after), 0);
  EXPECT_TRUE(S_ISCHR(after.st_mode));
  EXPECT_EQ(after.st_rdev, before.st_rdev);
}

TEST(Output, AFullDeviceIsAnErrorAndStaysADevice) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "this system has no /dev/full";
  const auto result = testing::run_dyncomic({"demo", "-o", "/dev/full", "--format", "pdf"});
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_EQ(result.err, "/dev/full: cannot write: No space left on device\n");
  struct stat after {};
  ASSERT_EQ(::stat("/dev/full", &after), 0);
  EXPECT_TRUE(S_ISCHR(after.st_mode));
}

TEST(Output, AFifoIsWrittenInPlace) {
  const auto dir = temp_dir("fifo");
  const fs::path fifo = dir / "pipe.svg";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string received;
  std::thread reader([&] { received = read_file(fifo); });
  const auto result = testing::run_dyncomic({"demo", "-o", fifo.string()});
  reader.join();
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(received.rfind("<?xml", 0), 0u);
  EXPECT_TRUE(fs::is_fifo(fs::symlink_status(fifo)));
  fs::remove_all(dir);
}

TEST(Output, ALinkToAFileStaysALinkAndAReplacedFileKeepsItsMode) {
  const auto dir = temp_dir("link");
  const fs::path target = dir / "real.svg";
  const fs::path link = dir / "link.svg";
  std::ofstream(target) << "old\n";
  ASSERT_EQ(::chmod(target.c_str(), 0640), 0);
  fs::create_symlink(target, link);
  const auto result = testing::run_dyncomic({"demo", "-o", link.string()});
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(read_file(target).rfind("<?xml", 0), 0u);
  struct stat written {};
  ASSERT_EQ(::stat(target.c_str(), &written), 0);
  EXPECT_EQ(written.st_mode & 07777, 0640u);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 2);
  fs::remove_all(dir);
}

TEST(Output, AMissingFolderIsAClearError) {
  const auto result = testing::run_dyncomic({"demo", "-o", "/nonexistent-dyncomic/out.pdf"});
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_EQ(result.err,
            "/nonexistent-dyncomic/out.pdf: cannot create output: No such file or directory\n");
}

}  // namespace
}  // namespace dyncomic
