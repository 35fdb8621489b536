// A motion as read from a file: skeleton plus local channel values per frame.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "motion/skeleton.h"

namespace dyncomic {

struct Motion {
  std::string source;   // file name as given by the user, for messages and captions
  Skeleton skeleton;
  double frame_time = 0;  // seconds per frame, > 0
  int frame_count = 0;
  // frame_count × skeleton.channel_count values, frame after frame, in file
  // order: degrees for rotations, file units for positions.
  std::vector<double> channel_values;

  std::span<const double> frame(int f) const {
    const auto width = static_cast<std::size_t>(skeleton.channel_count);
    return {channel_values.data() + static_cast<std::size_t>(f) * width, width};
  }
};

}  // namespace dyncomic
