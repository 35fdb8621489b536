#include "dyncomic/cli/output.h"

#include <array>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <pthread.h>
#include <string>
#include <sys/stat.h>
#include <unistd.h>

#include <climits>

#include "dyncomic/cli/commands.h"
#include "dyncomic/common/error.h"

namespace dyncomic::cli {
namespace {

namespace fs = std::filesystem;

// The temporary file being written, for the signal handler. A fixed buffer
// and a flag, as an async-signal-safe handler may touch nothing else
// (signal-safety(7)); PATH_MAX is Linux's limit on a path passed to a call.
// The flag is a lock-free atomic, so a handler running on another thread
// (the tree's workers) sees the path only once it is whole.
std::array<char, PATH_MAX> pending_temp{};
std::atomic<bool> has_pending_temp{false};
static_assert(std::atomic<bool>::is_always_lock_free);

constexpr std::array kCleanupSignals{SIGINT, SIGTERM, SIGHUP};

extern "C" void remove_pending_temp_and_die(int signal_number) {
  if (has_pending_temp.load()) ::unlink(pending_temp.data());
  // Die of the signal, as without the handler: the shell (and a parent
  // waiting for us) sees "interrupted", not an exit code of ours.
  ::signal(signal_number, SIG_DFL);
  ::raise(signal_number);
}

// Blocks the cleanup signals while the pending temporary changes, so the
// handler never sees a path half copied or a file not yet registered.
class CleanupSignalsBlocked {
 public:
  CleanupSignalsBlocked() {
    sigset_t set;
    ::sigemptyset(&set);
    for (const int signal_number : kCleanupSignals) ::sigaddset(&set, signal_number);
    ::pthread_sigmask(SIG_BLOCK, &set, &saved_);
  }
  ~CleanupSignalsBlocked() { ::pthread_sigmask(SIG_SETMASK, &saved_, nullptr); }
  CleanupSignalsBlocked(const CleanupSignalsBlocked&) = delete;
  CleanupSignalsBlocked& operator=(const CleanupSignalsBlocked&) = delete;

 private:
  sigset_t saved_{};
};

[[noreturn]] void fail(const std::string& path, const std::string& what, int error) {
  throw InputError({path, 0, 0}, what + ": " + std::strerror(error));
}

// Writes all of `bytes`; returns 0 or the errno of the failed write.
int write_all(int fd, std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd, bytes.data(), bytes.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
  return 0;
}

// A device, FIFO or socket: written in place, never replaced (see output.h).
void write_in_place(const std::string& path, std::string_view bytes) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_TRUNC | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) fail(path, "cannot write output", errno);
  int error = write_all(fd, bytes);
  if (::close(fd) != 0 && error == 0) error = errno;
  if (error != 0) fail(path, "cannot write", error);
}

// A new file, or one that replaces the regular file `target` (real path, no
// links) atomically; `existing` is its stat when it exists.
void write_by_rename(const std::string& path, const std::filesystem::path& target,
                     const struct stat* existing, std::string_view bytes) {
  // The temporary sits beside the target so that rename() stays on one file system.
  std::string temp_name = ".";
  temp_name += target.filename().string();
  temp_name += ".XXXXXX";
  std::string temp = (target.parent_path() / temp_name).string();
  if (temp.size() >= pending_temp.size()) fail(path, "cannot create output", ENAMETOOLONG);
  int fd = -1;
  {
    const CleanupSignalsBlocked blocked;
    fd = ::mkstemp(temp.data());
    if (fd >= 0) {
      std::memcpy(pending_temp.data(), temp.c_str(), temp.size() + 1);
      has_pending_temp.store(true);
    }
  }
  if (fd < 0) fail(path, "cannot create output", errno);
  // mkstemp creates 0600: give the file the mode of the one it replaces, or
  // the one a plain open() would give a new file.
  mode_t mode = 0;
  if (existing != nullptr) {
    mode = existing->st_mode & 07777;
  } else {
    const mode_t mask = ::umask(0);
    ::umask(mask);
    mode = 0666 & ~mask;
  }
  int error = write_all(fd, bytes);
  if (error == 0 && ::fchmod(fd, mode) != 0) error = errno;
  // Flushed before the rename, so a crash cannot leave the new name with
  // only part of the bytes behind it.
  if (error == 0 && ::fsync(fd) != 0 && errno != EINVAL && errno != EROFS) error = errno;
  if (::close(fd) != 0 && error == 0) error = errno;
  {
    const CleanupSignalsBlocked blocked;
    if (error == 0 && std::rename(temp.c_str(), target.c_str()) != 0) error = errno;
    if (error != 0) ::unlink(temp.c_str());
    has_pending_temp.store(false);
  }
  if (error != 0) fail(path, "cannot write", error);
}

}  // namespace

void write_output(const std::string& path, std::string_view bytes) {
  if (path == "-") {
    if (const int error = write_all(STDOUT_FILENO, bytes); error != 0)
      fail("standard output", "cannot write", error);
    return;
  }
  struct stat followed {};
  if (::stat(path.c_str(), &followed) != 0) {
    // Nothing there (or a dangling link, which the new file replaces).
    write_by_rename(path, std::filesystem::path(path), nullptr, bytes);
    return;
  }
  if (S_ISDIR(followed.st_mode)) fail(path, "cannot write output", EISDIR);
  if (!S_ISREG(followed.st_mode)) {
    write_in_place(path, bytes);
    return;
  }
  std::error_code ec;
  const std::filesystem::path target = std::filesystem::canonical(path, ec);
  if (ec) fail(path, "cannot write output", ec.value());
  write_by_rename(path, target, &followed, bytes);
}

void remove_temporary_output_on_signals() {
  for (const int signal_number : kCleanupSignals) {
    struct sigaction action {};
    if (::sigaction(signal_number, nullptr, &action) != 0 || action.sa_handler == SIG_IGN) continue;
    action = {};
    action.sa_handler = remove_pending_temp_and_die;
    ::sigemptyset(&action.sa_mask);
    ::sigaction(signal_number, &action, nullptr);
  }
}

void check_output_path(const std::string& option, const std::string& output,
                       std::span<const std::string> inputs) {
  if (output.empty() || output == "-") return;
  for (const std::string& input : inputs) {
    if (input.empty() || input == "-") continue;
    std::error_code ec;
    if (std::filesystem::equivalent(output, input, ec) && !ec) {
      throw UsageError(option + " " + output + ": that is the input " + input +
                       ", which writing would destroy; choose another output file");
    }
  }
}

void check_distinct_outputs(const std::string& option_a, const std::string& output_a,
                            const std::string& option_b, const std::string& output_b) {
  if (output_a.empty() || output_b.empty()) return;
  if (output_a == "-" && output_b == "-") {
    throw UsageError(option_a + " - and " + option_b +
                     " -: only one of them can go to standard output");
  }
  if (output_a == "-" || output_b == "-") return;
  std::error_code ec_a, ec_b;
  const fs::path a = fs::weakly_canonical(output_a, ec_a);
  const fs::path b = fs::weakly_canonical(output_b, ec_b);
  const bool same = (!ec_a && !ec_b && a == b) || fs::equivalent(output_a, output_b, ec_a);
  if (same) {
    throw UsageError(option_a + " " + output_a + " and " + option_b + " " + output_b +
                     " are one file: give each its own");
  }
}

}  // namespace dyncomic::cli
