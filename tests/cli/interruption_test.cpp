// An interrupted command (SIGINT from the terminal, SIGTERM from a job
// system) leaves no partial output and no temporary file, and a file it
// would have replaced stays as it was: a real long comic is interrupted
// while it computes and while it writes.
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <poll.h>
#include <spawn.h>
#include <string>
#include <sys/inotify.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/run_command.h"
#include "support/shared_data.h"

extern char** environ;

namespace dyncomic {
namespace {

namespace fs = std::filesystem;

// The example played this many times one after another (bench/concat_bvh.py):
// 40 × 780 frames at 60 fps, 8.7 minutes, a comic of several seconds.
constexpr int kRepeats = 40;

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Starts `dyncomic ARGS...`, its output streams closed.
pid_t spawn_quietly(const std::vector<std::string>& dyncomic_args) {
  std::vector<std::string> args{DYNCOMIC_EXE};
  args.insert(args.end(), dyncomic_args.begin(), dyncomic_args.end());
  std::vector<char*> argv;
  for (const std::string& arg : args) argv.push_back(const_cast<char*>(arg.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  const int spawned = posix_spawn(&pid, DYNCOMIC_EXE, &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  EXPECT_EQ(spawned, 0);
  return pid;
}

int wait_for(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return status;
}

class Interruption : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("dyncomic-test-interrupt-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "out");
    motion_ = dir_ / "long.bvh";
    const auto made = testing::run_program(
        "python3",
        {(fs::path(DYNCOMIC_SOURCE_DIR) / "bench" / "concat_bvh.py").string(), motion_.string(),
         testing::example_motion().string(), "--repeat", std::to_string(kRepeats)});
    if (made.exit_code != 0) motion_.clear();
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }

  void SetUp() override {
    if (motion_.empty()) GTEST_SKIP() << "python3 could not make the long motion";
    for (const auto& entry : fs::directory_iterator(dir_ / "out")) fs::remove_all(entry);
    std::ofstream(output()) << "the previous comic\n";
  }

  static fs::path output() { return dir_ / "out" / "comic.pdf"; }

  // Starts `dyncomic comic LONG -o OUTPUT`.
  static pid_t start_comic() {
    return spawn_quietly({"comic", motion_.string(), "-o", output().string()});
  }

  // The names in the output folder.
  static std::vector<std::string> left_behind() {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir_ / "out"))
      names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }

  static inline fs::path dir_, motion_;
};

TEST_F(Interruption, WhileComputingLeavesThePreviousFileAndNothingElse) {
  for (const int signal_number : {SIGINT, SIGTERM}) {
    SCOPED_TRACE(strsignal(signal_number));
    const pid_t pid = start_comic();
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    ASSERT_EQ(::kill(pid, signal_number), 0);
    const int status = wait_for(pid);
    ASSERT_TRUE(WIFSIGNALED(status)) << "the comic finished before the signal; status " << status;
    EXPECT_EQ(WTERMSIG(status), signal_number);
    EXPECT_EQ(left_behind(), std::vector<std::string>{"comic.pdf"});
    EXPECT_EQ(read_file(output()), "the previous comic\n");
  }
}

// The signal arrives the moment the temporary output appears beside the
// target (inotify), while its bytes are being written: the handler removes
// it before the process dies. Where the write wins the race (the rename is
// done with the signals blocked) the output is the whole new comic.
TEST_F(Interruption, WhileWritingRemovesTheTemporaryFile) {
  const int watch_fd = ::inotify_init1(IN_CLOEXEC);
  ASSERT_GE(watch_fd, 0);
  ASSERT_GE(::inotify_add_watch(watch_fd, (dir_ / "out").c_str(), IN_CREATE), 0);
  const pid_t pid = start_comic();
  bool signalled = false;
  int status = 0;
  bool exited = false;
  alignas(inotify_event) char buffer[4096];
  while (!signalled && !exited) {
    pollfd ready{watch_fd, POLLIN, 0};
    if (::poll(&ready, 1, 100) <= 0) {
      // Nothing created yet: stop waiting if the command ended without output.
      exited = ::waitpid(pid, &status, WNOHANG) == pid;
      continue;
    }
    const ssize_t n = ::read(watch_fd, buffer, sizeof buffer);
    if (n <= 0) break;
    for (ssize_t at = 0; at < n;) {
      const auto* event = reinterpret_cast<const inotify_event*>(buffer + at);
      if (event->len > 0 && event->name[0] == '.') {
        ::kill(pid, SIGTERM);
        signalled = true;
        break;
      }
      at += static_cast<ssize_t>(sizeof(inotify_event) + event->len);
    }
  }
  ::close(watch_fd);
  if (!exited) status = wait_for(pid);
  ASSERT_TRUE(signalled) << "no temporary file appeared";
  EXPECT_EQ(left_behind(), std::vector<std::string>{"comic.pdf"});
  if (WIFSIGNALED(status)) {
    EXPECT_EQ(WTERMSIG(status), SIGTERM);
    EXPECT_EQ(read_file(output()), "the previous comic\n");
  } else {
    EXPECT_EQ(WEXITSTATUS(status), 0);
    EXPECT_EQ(read_file(output()).rfind("%PDF-", 0), 0u);
  }
}

// A catalog interrupted while it builds trees into its cache: no book is
// written, every entry in the cache is whole, and a rerun takes those
// entries instead of building them again, sweeps what the interrupted run
// left half-written, and writes the same bytes as a run without the cache.
TEST(CatalogInterruption, LeavesWholeCacheEntriesThatARerunGoesOnFrom) {
  DYNCOMIC_REQUIRE_SHARED_DATA();
  const fs::path dir =
      fs::temp_directory_path() / ("dyncomic-test-catalog-interrupt-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "lib");
  fs::create_directories(dir / "out");
  // 60 real clips: long enough to be caught in the middle at any build speed.
  constexpr std::size_t kClips = 60;
  std::vector<fs::path> clips;
  for (const auto& entry :
       fs::recursive_directory_iterator(testing::shared_data_dir() / "bandai-1" / "data"))
    if (entry.path().extension() == ".bvh") clips.push_back(entry.path());
  std::sort(clips.begin(), clips.end());
  ASSERT_GE(clips.size(), kClips);
  clips.resize(kClips);
  for (const fs::path& clip : clips) fs::copy_file(clip, dir / "lib" / clip.filename());
  const std::string lib = (dir / "lib").string(), cache = (dir / "cache").string();
  const fs::path book = dir / "out" / "book.pdf";
  const testing::CommandResult reference = testing::run_dyncomic(
      {"catalog", lib, "--no-cache", "--quiet", "-o", (dir / "ref.pdf").string()});
  ASSERT_EQ(reference.exit_code, 0) << reference.err;

  // The trees' entries, the drawn rows' entries and the temporaries.
  struct Entries {
    std::vector<fs::path> trees, rows, temporaries;
  };
  const auto entries = [&] {
    Entries found;
    if (fs::exists(cache))
      for (const auto& entry : fs::directory_iterator(cache)) {
        const fs::path& path = entry.path();
        if (path.filename().string().front() == '.')
          found.temporaries.push_back(path);
        else
          (path.extension() == ".json" ? found.trees : found.rows).push_back(path);
      }
    return found;
  };
  const pid_t pid =
      spawn_quietly({"catalog", lib, "--cache", cache, "-j", "2", "-o", book.string()});
  // Interrupted once a few trees are in the cache.
  for (int waited = 0; entries().trees.size() < 5 && waited < 6000; ++waited)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_EQ(::kill(pid, SIGINT), 0);
  const int status = wait_for(pid);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the catalog finished before the signal; status " << status;
  EXPECT_EQ(WTERMSIG(status), SIGINT);
  EXPECT_TRUE(fs::is_empty(dir / "out"));

  const auto [whole, rows, temporaries] = entries();
  ASSERT_GE(whole.size(), 5u);
  EXPECT_LT(whole.size(), kClips);
  EXPECT_LE(rows.size(), whole.size());  // a motion's rows are drawn from its tree
  for (const fs::path& entry : whole) {
    const nlohmann::json json = nlohmann::json::parse(read_file(entry));  // whole, or this throws
    EXPECT_EQ(json.at("format"), "dyncomic-tree-cache") << entry;
    EXPECT_EQ(json.at("key"), entry.stem().string()) << entry;
  }
  for (const fs::path& entry : rows) {
    EXPECT_EQ(entry.extension(), ".pdf") << entry;
    const std::string bytes = read_file(entry);
    EXPECT_EQ(bytes.rfind("dyncomic-rows-cache ", 0), 0u) << entry;
    EXPECT_NE(bytes.find(" " + entry.stem().string() + " "), std::string::npos) << entry;
    // Whole: the PDF's end is there.
    EXPECT_NE(bytes.find("%%EOF", bytes.size() - 16), std::string::npos) << entry;
  }
  // What was being written when the signal came is an hour old by the
  // rerun (as if left by a run long gone), so the rerun sweeps it.
  for (const fs::path& temporary : temporaries) {
    EXPECT_EQ(temporary.filename().string().front(), '.') << temporary;
    fs::last_write_time(temporary, fs::file_time_type::clock::now() - std::chrono::hours(2));
  }

  const testing::CommandResult rerun =
      testing::run_dyncomic({"catalog", lib, "--cache", cache, "-j", "2", "-o", book.string()});
  ASSERT_EQ(rerun.exit_code, 0) << rerun.err;
  EXPECT_NE(rerun.err.find("(" + std::to_string(whole.size()) + " trees and " +
                           std::to_string(rows.size()) + " drawn rows from the cache)"),
            std::string::npos)
      << rerun.err;
  EXPECT_EQ(read_file(book), read_file(dir / "ref.pdf"));
  EXPECT_EQ(entries().trees.size(), kClips);
  EXPECT_EQ(entries().rows.size(), kClips);
  EXPECT_TRUE(entries().temporaries.empty());
  fs::remove_all(dir);
}

}  // namespace
}  // namespace dyncomic
