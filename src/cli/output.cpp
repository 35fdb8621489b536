#include "cli/output.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>

#include "common/error.h"

namespace dyncomic::cli {
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw InputError({path, 0, 0}, what + ": " + std::strerror(errno));
}

void write_all(int fd, std::string_view bytes, const std::string& path) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd, bytes.data(), bytes.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      fail(path, "cannot write");
    }
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
}

}  // namespace

void write_output(const std::string& path, std::string_view bytes) {
  if (path == "-") {
    write_all(STDOUT_FILENO, bytes, "<stdout>");
    return;
  }
  const std::filesystem::path target(path);
  if (std::filesystem::is_directory(target)) {
    errno = EISDIR;
    fail(path, "cannot write output");
  }
  // The temporary sits beside the target so that rename() stays on one file system.
  std::string temp_name = ".";
  temp_name += target.filename().string();
  temp_name += ".XXXXXX";
  std::string temp = (target.parent_path() / temp_name).string();
  const int fd = ::mkstemp(temp.data());
  if (fd < 0) fail(path, "cannot create output");
  // mkstemp creates 0600; give the file the mode a plain open() would.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  bool ok = true;
  try {
    write_all(fd, bytes, path);
  } catch (...) {
    ok = false;
  }
  ok = ok && ::fchmod(fd, 0666 & ~mask) == 0;
  ok = ::close(fd) == 0 && ok;
  if (!ok) {
    const int saved = errno;
    ::unlink(temp.c_str());
    errno = saved;
    fail(path, "cannot write");
  }
  if (std::rename(temp.c_str(), path.c_str()) != 0) {
    const int saved = errno;
    ::unlink(temp.c_str());
    errno = saved;
    fail(path, "cannot write output");
  }
}

}  // namespace dyncomic::cli
