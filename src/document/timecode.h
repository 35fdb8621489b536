// SMPTE timecode (SMPTE ST 12-1): HH:MM:SS:FF labels of frames at a video
// rate, as editors and storyboard tools write them; drop-frame labels
// (HH:MM:SS;FF) at 29.97 and 59.94 fps.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace dyncomic {

// A timecode rate: frames per second and how frames are labelled.
struct TimecodeRate {
  double fps = 24;   // frames per second (30000/1001 for "29.97")
  int nominal = 24;  // frames labelled per second (FF runs 0 to nominal − 1)
  // Drop-frame: labels ;00 and ;01 (;00 to ;03 at 59.94) skipped at each
  // minute but every tenth, so labels keep to the clock at 29.97 fps.
  bool drop_frame = false;
};

// The standard rates: 23.976, 24, 25, 29.97 (drop-frame), 30, 48, 50,
// 59.94 (drop-frame), 60, 120. `fps` must be one of them (within 0.005);
// throws RequestError (`field`) naming them otherwise.
TimecodeRate timecode_rate(double fps, const std::string& field = "timecode_fps");

// The standard rate nearest to `fps` (a motion's own rate): 120 for 120,
// 30 for 30, 29.97 for 29.97, 25 for 24.5.
TimecodeRate nearest_timecode_rate(double fps);

// Frame `frame` (0 = 00:00:00:00) labelled at `rate`, wrapping at 24 hours.
std::string timecode_text(std::int64_t frame, const TimecodeRate& rate);

// The frame a label "HH:MM:SS:FF" (or "HH:MM:SS;FF") names at `rate`.
// Throws RequestError (`field`) for text that is no timecode, fields out of
// range, or a drop-frame label that is skipped.
std::int64_t parse_timecode(std::string_view text, const TimecodeRate& rate,
                            const std::string& field = "timecode_start");

// A clock of labels: `start` is the frame label of the motion's time 0.
struct TimecodeClock {
  TimecodeRate rate;
  std::int64_t start = 0;
};

// The label of the timecode frame that shows the instant `seconds` after
// the motion's start.
std::string timecode_at(double seconds, const TimecodeClock& clock);

}  // namespace dyncomic
