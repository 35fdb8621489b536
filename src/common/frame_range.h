// An inclusive range of frames.
#pragma once

namespace dyncomic {

// Frames [first, last], 0-based, inclusive; first <= last.
struct FrameRange {
  int first = 0;
  int last = 0;

  int size() const { return last - first + 1; }
  bool contains(int frame) const { return first <= frame && frame <= last; }
  friend bool operator==(const FrameRange&, const FrameRange&) = default;
};

}  // namespace dyncomic
