// A whole input file in memory, for the readers of every format.
#pragma once

#include <cstddef>
#include <limits>
#include <string>
#include <string_view>

namespace dyncomic {

// A read-only view of a whole file: mapped where the file is a regular one
// (no copy of a large capture), read into memory otherwise (pipes, "-" for
// standard input).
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
  const char* mapped_ = nullptr;
  std::size_t size_ = 0;
  std::string owned_;
};

// "12.5 MiB", "3 bytes": a size for messages.
std::string byte_size_text(std::size_t bytes);

}  // namespace dyncomic
