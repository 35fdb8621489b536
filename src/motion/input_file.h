// A whole input file in memory, for the readers of every format.
#pragma once

#include <cstddef>
#include <limits>
#include <string>
#include <string_view>

namespace dyncomic {

// A read-only view of a whole file: a regular one of a few MiB or more is
// read into memory backed by huge pages where the system has them (on our
// virtual machines a page's first touch is what costs: reading a long
// capture so is twice as fast as through a mapping of 4 KiB pages), a
// smaller one is mapped, anything else (pipes, "-" for standard input) is
// read into a string.
class InputFile {
 public:
  static constexpr std::size_t kNoLimit = std::numeric_limits<std::size_t>::max();

  // Throws InputError (file only) for a folder, a file that cannot be opened
  // or read, and one larger than `max_bytes` (checked before anything is
  // mapped or, for a pipe, as it is read, so the limit bounds memory).
  // `what` names the file in messages ("motion file", "skeleton file").
  explicit InputFile(const std::string& path, std::size_t max_bytes = kNoLimit,
                     std::string_view what = "motion file");
  ~InputFile();
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;

  std::string_view bytes() const { return mapped_ ? std::string_view(mapped_, size_) : owned_; }

 private:
  // Reads the open regular file `fd` of size_ bytes into a huge-page block;
  // false (nothing kept) where the block cannot be had or the read fails.
  bool read_into_huge_pages(int fd);

  const char* mapped_ = nullptr;  // the file's bytes, when mapped or read so
  std::size_t size_ = 0;
  void* region_ = nullptr;  // the mapping to unmap: the file's, or the huge-page block
  std::size_t region_size_ = 0;
  std::string owned_;
};

// "12.5 MiB", "3 bytes": a size for messages.
std::string byte_size_text(std::size_t bytes);

}  // namespace dyncomic
