// A motion as read from a file: skeleton plus local channel values per frame.
#pragma once

#include <cstddef>
#include <memory>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "dyncomic/motion/skeleton.h"

namespace dyncomic {

// Asks the kernel to back [data, data + bytes) with huge pages where it can
// (Linux transparent huge pages in their `madvise` mode, Debian's default;
// elsewhere, or below a few megabytes, nothing): the first touch of a
// long capture's channel values then faults once per 2 MiB instead of once
// per 4 KiB, a third of the time `info` takes on one.
void advise_huge_pages(void* data, std::size_t bytes) noexcept;

// An allocator whose value-initialisation leaves doubles uninitialised: the
// reader sizes the channel values once and parses into them on all cores,
// so zero-filling them first would only touch every page twice (about a
// quarter of the time `info` takes on a long capture). Large blocks are
// advised to huge pages (advise_huge_pages).
template <typename T>
struct UninitializedAllocator : std::allocator<T> {
  template <typename U>
  struct rebind {
    using other = UninitializedAllocator<U>;
  };
  UninitializedAllocator() = default;
  template <typename U>
  UninitializedAllocator(const UninitializedAllocator<U>&) noexcept {}
  T* allocate(std::size_t n) {
    T* const data = std::allocator<T>::allocate(n);
    advise_huge_pages(data, n * sizeof(T));
    return data;
  }
  template <typename U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;
  }
  template <typename U, typename... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};

using ChannelValues = std::vector<double, UninitializedAllocator<double>>;

struct Motion {
  std::string source;  // file name as given by the user, for messages and captions
  Skeleton skeleton;
  double frame_time = 0;  // seconds per frame, > 0
  int frame_count = 0;    // 0 for a skeleton only (a rest pose, `Frames: 0`)
  int frames_line = 0;    // line of the frame count in the file, for messages (0: none)
  // frame_count × skeleton.channel_count values, frame after frame, in file
  // order: degrees for rotations, file units for positions.
  ChannelValues channel_values;

  std::span<const double> frame(int f) const {
    const auto width = static_cast<std::size_t>(skeleton.channel_count);
    return {channel_values.data() + static_cast<std::size_t>(f) * width, width};
  }
};

}  // namespace dyncomic
