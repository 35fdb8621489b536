#include "dyncomic/motion/input_file.h"

#include <cerrno>
#include <cstdio>
#include <fcntl.h>
#include <filesystem>
#include <iostream>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include "dyncomic/common/error.h"

namespace dyncomic {
namespace {

[[noreturn]] void too_large(const std::string& path, std::string_view what, std::size_t limit) {
  throw InputError({path, 0, 0}, "the " + std::string(what) + " is larger than the " +
                                     byte_size_text(limit) + " this reader accepts");
}

}  // namespace

std::string byte_size_text(std::size_t bytes) {
  if (bytes < 1024) return std::to_string(bytes) + (bytes == 1 ? " byte" : " bytes");
  char text[32];
  const double kib = static_cast<double>(bytes) / 1024.0;
  if (kib < 1024)
    std::snprintf(text, sizeof text, "%.4g KiB", kib);
  else if (kib < 1024.0 * 1024.0)
    std::snprintf(text, sizeof text, "%.4g MiB", kib / 1024.0);
  else
    std::snprintf(text, sizeof text, "%.4g GiB", kib / (1024.0 * 1024.0));
  return text;
}

InputFile::InputFile(const std::string& path, std::size_t max_bytes, std::string_view what) {
  int fd = 0;
  if (path != "-") {
    std::error_code error;
    if (std::filesystem::is_directory(path, error))
      throw InputError({path, 0, 0}, "is a folder, not a " + std::string(what));
    fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) throw InputError({path, 0, 0}, "cannot open the " + std::string(what));
    struct stat status {};
    if (::fstat(fd, &status) == 0 && S_ISREG(status.st_mode) && status.st_size > 0) {
      size_ = static_cast<std::size_t>(status.st_size);
      if (size_ > max_bytes) {
        ::close(fd);
        too_large(path, what, max_bytes);
      }
      void* mapped = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
      if (mapped != MAP_FAILED) {
        mapped_ = static_cast<const char*>(mapped);
        ::close(fd);
        return;
      }
    }
    size_ = 0;
  }
  char buffer[1 << 16];
  for (ssize_t n; (n = ::read(fd, buffer, sizeof buffer)) != 0;) {
    if (n < 0) {
      if (errno == EINTR) continue;
      if (fd != 0) ::close(fd);
      throw InputError({path, 0, 0}, "cannot read the " + std::string(what));
    }
    if (owned_.size() + static_cast<std::size_t>(n) > max_bytes) {
      if (fd != 0) ::close(fd);
      too_large(path, what, max_bytes);
    }
    owned_.append(buffer, static_cast<std::size_t>(n));
  }
  if (fd != 0) ::close(fd);
}

InputFile::~InputFile() {
  if (mapped_) ::munmap(const_cast<char*>(mapped_), size_);
}

}  // namespace dyncomic
