#include "dyncomic/document/captions.h"

#include <gtest/gtest.h>

namespace dyncomic {
namespace {

Poses timing(double frame_time, int first_source_frame) {
  Poses poses;
  poses.source = "/data/takes/131_03.bvh";
  poses.frame_time = frame_time;
  poses.first_source_frame = first_source_frame;
  poses.frame_count = 100000;
  return poses;
}

TEST(CaptionText, Placeholders) {
  struct Case {
    const char* format;
    double frame_time;
    int offset;
    FrameRange frames;
    const char* expected;
  };
  const Case cases[] = {
      {"{frames}\n{time}",
       1 / 120.0,
       0,
       {0, 119},
       "frames 0\xE2\x80\x93"
       "119\n0.00\xE2\x80\x93"
       "1.00 s"},
      {"{first}-{last} {start}/{end}", 1 / 60.0, 0, {30, 59}, "30-59 0.50/1.00"},
      // Frames and times as numbered in the file after a --frames selection.
      {"{frames} {time}",
       0.5,
       10,
       {0, 3},
       "frames 10\xE2\x80\x93"
       "13 5.00\xE2\x80\x93"
       "7.00 s"},
      // From a minute on, minutes and seconds (no unit).
      {"{time}",
       1.0,
       0,
       {59, 61},
       "59.00\xE2\x80\x93"
       "1:02.00"},
      {"{duration}", 1 / 30.0, 0, {0, 44}, "1.50 s"},
      {"#{panel} {motion}", 1.0, 0, {0, 0}, "#7 131_03"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.format);
    EXPECT_EQ(caption_text(c.format, timing(c.frame_time, c.offset), c.frames, 7), c.expected);
  }
}

TEST(FormatSeconds, MinutesFromSixty) {
  EXPECT_EQ(format_seconds(0), "0.00");
  EXPECT_EQ(format_seconds(59.994), "59.99");
  EXPECT_EQ(format_seconds(60), "1:00.00");
  EXPECT_EQ(format_seconds(612.88), "10:12.88");
  EXPECT_EQ(format_seconds(119.999), "2:00.00");  // rounds before splitting
}

TEST(MotionName, Stem) {
  EXPECT_EQ(motion_name(timing(1, 0)), "131_03");
  Poses stdin_poses;
  stdin_poses.source = "-";
  EXPECT_EQ(motion_name(stdin_poses), "motion");
}

TEST(PageBandText, Placeholders) {
  const PageText values{"Walk", "131_03", "131_03.bvh", 2, 5};
  EXPECT_EQ(page_band_text("{title} ({motion}, {file}) page {page} of {pages}", values),
            "Walk (131_03, 131_03.bvh) page 2 of 5");
  EXPECT_EQ(page_band_text("{page}{page}", values), "22");
}

TEST(MotionFileName, WithoutFolder) {
  Poses poses;
  poses.source = "/data/takes/131_03.bvh";
  EXPECT_EQ(motion_file_name(poses), "131_03.bvh");
  poses.source = "-";
  EXPECT_EQ(motion_file_name(poses), "stdin");
}

}  // namespace
}  // namespace dyncomic
