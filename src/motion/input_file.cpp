#include "dyncomic/motion/input_file.h"

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <fcntl.h>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sys/mman.h>
#include <sys/stat.h>
#include <system_error>
#include <thread>
#include <unistd.h>

#include "dyncomic/common/error.h"

namespace dyncomic {
namespace {

// From this size on a regular file is read into huge pages (InputFile).
constexpr std::size_t kHugePageReadBytes = std::size_t{4} << 20;
constexpr std::size_t kHugePage = std::size_t{2} << 20;
// From this size on it is read in two halves at once.
constexpr std::size_t kParallelReadBytes = std::size_t{16} << 20;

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
      if (size_ >= kHugePageReadBytes && read_into_huge_pages(fd)) {
        ::close(fd);
        return;
      }
      void* mapped = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
      if (mapped != MAP_FAILED) {
        mapped_ = static_cast<const char*>(mapped);
        region_ = mapped;
        region_size_ = size_;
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

bool InputFile::read_into_huge_pages(int fd) {
  // A block of whole huge pages, aligned to one, advised to be backed so.
  const std::size_t bytes = (size_ + kHugePage - 1) / kHugePage * kHugePage;
  void* const region = ::mmap(nullptr, bytes + kHugePage, PROT_READ | PROT_WRITE,
                              MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (region == MAP_FAILED) return false;
  const auto start = reinterpret_cast<std::uintptr_t>(region);
  char* const data = reinterpret_cast<char*>((start + kHugePage - 1) / kHugePage * kHugePage);
#if defined(MADV_HUGEPAGE)
  ::madvise(data, bytes, MADV_HUGEPAGE);  // advice: without it, plain pages
#endif
  // [begin, end) of the file into data; how many bytes it held (fewer where
  // the file shrank), or nothing on a read error.
  const auto read_range = [&](std::size_t begin, std::size_t end) -> std::optional<std::size_t> {
    std::size_t at = begin;
    while (at < end) {
      const ssize_t n = ::pread(fd, data + at, end - at, static_cast<off_t>(at));
      if (n == 0) break;
      if (n < 0) {
        if (errno == EINTR) continue;
        return std::nullopt;
      }
      at += static_cast<std::size_t>(n);
    }
    return at - begin;
  };
  // A long capture's halves side by side: copying and first touching the
  // pages are most of the read.
  std::size_t half = size_ >= kParallelReadBytes ? size_ / 2 : size_;
  std::optional<std::size_t> second = 0;
  std::optional<std::size_t> first;
  {
    std::jthread other;
    if (half < size_) {
      try {
        other = std::jthread([&] { second = read_range(half, size_); });
      } catch (const std::system_error&) {
        half = size_;  // no thread to be had: all on this one
      }
    }
    first = read_range(0, half);
  }
  if (!first || !second) {
    ::munmap(region, bytes + kHugePage);
    return false;  // the mapping is tried next, and says why it fails
  }
  // A file that shrank between its size and its read ends at its first part's end.
  const std::size_t got = *first < half ? *first : half + *second;
  mapped_ = data;
  size_ = got;
  region_ = region;
  region_size_ = bytes + kHugePage;
  return true;
}

InputFile::~InputFile() {
  if (region_) ::munmap(region_, region_size_);
}

}  // namespace dyncomic
