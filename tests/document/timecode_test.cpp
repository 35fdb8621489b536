// SMPTE timecode: known labels at the standard rates (SMPTE ST 12-1's
// drop-frame counting at 29.97 and 59.94), start offsets, and the captions'
// {timecode} of real frame times.
#include "dyncomic/document/timecode.h"

#include <gtest/gtest.h>

#include "dyncomic/common/error.h"
#include "dyncomic/document/captions.h"

namespace dyncomic {
namespace {

TEST(Timecode, KnownLabelsAtEveryRate) {
  struct Case {
    double fps;
    std::int64_t frame;
    const char* label;
  };
  const Case cases[] = {
      {24, 0, "00:00:00:00"},
      {24, 23, "00:00:00:23"},
      {24, 24, "00:00:01:00"},
      {24, 24 * 3600, "01:00:00:00"},
      {25, 25 * 61 + 3, "00:01:01:03"},
      {25, 25 * 86400, "00:00:00:00"},  // wraps at 24 hours
      // 29.97 drop-frame: ;00 and ;01 are skipped at every minute but each tenth.
      {29.97, 1799, "00:00:59;29"},
      {29.97, 1800, "00:01:00;02"},
      {29.97, 3597, "00:01:59;29"},
      {29.97, 3598, "00:02:00;02"},
      {29.97, 17981, "00:09:59;29"},
      {29.97, 17982, "00:10:00;00"},
      {29.97, 17984, "00:10:00;02"},
      {29.97, 107892, "01:00:00;00"},  // an hour of 29.97 fps is 107 892 frames
      {30, 1800, "00:01:00:00"},
      {30, 108000, "01:00:00:00"},
      {59.94, 3599, "00:00:59;59"},
      {59.94, 3600, "00:01:00;04"},
      {59.94, 215784, "01:00:00;00"},
      {60, 3601, "00:01:00:01"},
      {60, 60 * 3600 - 1, "00:59:59:59"},
      {120, 239, "00:00:01:119"},
      {120, 120 * 90, "00:01:30:00"},
      {23.976, 24 * 60, "00:01:00:00"},  // counted at 24, non-drop
  };
  for (const Case& c : cases) {
    const TimecodeRate rate = timecode_rate(c.fps);
    EXPECT_EQ(timecode_text(c.frame, rate), c.label) << c.fps << " fps, frame " << c.frame;
    // And back: every label names its frame.
    if (c.frame < 24 * 3600 * static_cast<std::int64_t>(rate.nominal) * 9 / 10) {
      EXPECT_EQ(parse_timecode(c.label, rate), c.frame) << c.label;
    }
  }
}

TEST(Timecode, DropFrameLabelsRoundTripAcrossAnHour) {
  const TimecodeRate rate = timecode_rate(29.97);
  std::string previous;
  for (std::int64_t frame = 0; frame < 107892 + 60; ++frame) {
    const std::string label = timecode_text(frame, rate);
    ASSERT_EQ(parse_timecode(label, rate), frame) << label;
    ASSERT_NE(label, previous);
    previous = label;
  }
}

TEST(Timecode, StartOffset) {
  // A take that starts at 01:00:00:00 (the editors' convention for reel 1).
  const TimecodeRate rate25 = timecode_rate(25);
  const TimecodeClock clock{rate25, parse_timecode("01:00:00:00", rate25)};
  EXPECT_EQ(timecode_at(0, clock), "01:00:00:00");
  EXPECT_EQ(timecode_at(1.0, clock), "01:00:01:00");
  EXPECT_EQ(timecode_at(61.12, clock), "01:01:01:03");
  const TimecodeRate df = timecode_rate(29.97);
  const TimecodeClock ntsc{df, parse_timecode("00:59:59;28", df)};
  EXPECT_EQ(timecode_at(0, ntsc), "00:59:59;28");
  EXPECT_EQ(timecode_at(2 * 1001.0 / 30000, ntsc), "01:00:00;00");
  // 1800 frames at 29.97 fps last 60.06 s: the label that skips two.
  EXPECT_EQ(timecode_at(60.06, TimecodeClock{df, 0}), "00:01:00;02");
}

TEST(Timecode, RatesAndBadLabels) {
  EXPECT_TRUE(timecode_rate(29.97).drop_frame);
  EXPECT_TRUE(timecode_rate(30000.0 / 1001).drop_frame);
  EXPECT_FALSE(timecode_rate(23.976).drop_frame);
  EXPECT_EQ(nearest_timecode_rate(120).nominal, 120);
  EXPECT_EQ(nearest_timecode_rate(30).nominal, 30);
  EXPECT_FALSE(nearest_timecode_rate(30).drop_frame);
  EXPECT_TRUE(nearest_timecode_rate(29.97).drop_frame);
  EXPECT_EQ(nearest_timecode_rate(24.6).nominal, 25);
  EXPECT_EQ(nearest_timecode_rate(100).nominal, 120);
  try {
    timecode_rate(31);
    FAIL() << "31 fps is no timecode rate";
  } catch (const RequestError& e) {
    EXPECT_EQ(e.field(), "timecode_fps");
    EXPECT_NE(e.message().find("29.97"), std::string::npos) << e.message();
  }
  const TimecodeRate rate24 = timecode_rate(24);
  for (const char* bad : {"", "1:00:00:00", "01:00:00", "01:60:00:00", "24:00:00:00", "01:00:00:24",
                          "01:00:00:00x", "aa:bb:cc:dd"})
    EXPECT_THROW(parse_timecode(bad, rate24), RequestError) << bad;
  // A drop-frame label that does not exist: the first two of minute 1.
  EXPECT_THROW(parse_timecode("00:01:00;00", timecode_rate(29.97)), RequestError);
  EXPECT_EQ(parse_timecode("00:10:00;00", timecode_rate(29.97)), 17982);
}

TEST(Timecode, CaptionsShowTheFirstFramesLabel) {
  Poses poses;
  poses.source = "take.bvh";
  poses.frame_time = 1 / 120.0;
  poses.frame_count = 1000;
  // The motion's own rate (120) by default, from 00:00:00:00.
  EXPECT_EQ(caption_text("#{panel} {timecode}", poses, {120, 239}, 3), "#3 00:00:01:00");
  EXPECT_EQ(caption_text("{timecode-out}", poses, {120, 239}, 3), "00:00:02:00");
  // At 24 fps from 01:00:00:00: frame 120 of a 120 fps take is 1 s in.
  const TimecodeRate rate = timecode_rate(24);
  const TimecodeClock clock{rate, parse_timecode("01:00:00:00", rate)};
  EXPECT_EQ(caption_text("{timecode}", poses, {120, 239}, 1, {&clock, ""}), "01:00:01:00");
  // A note, and a note line that goes when there is none.
  EXPECT_EQ(caption_text("#{panel}\n{note}", poses, {0, 9}, 1, {nullptr, "Enter left."}),
            "#1\nEnter left.");
  EXPECT_EQ(caption_text("#{panel}\n{note}", poses, {0, 9}, 1), "#1");
}

}  // namespace
}  // namespace dyncomic
