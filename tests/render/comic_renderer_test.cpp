#include "dyncomic/render/comic_renderer.h"

#include <gtest/gtest.h>

#include "dyncomic/compose/page_planner.h"
#include "dyncomic/layout/resources.h"
#include "dyncomic/tree/tree_builder.h"

#include "pdf_inspect.h"
#include "support/motion_files.h"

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

// The shipped example end to end through the library: one outline entry per
// motion, one child per page when a motion takes several.
TEST(RenderComics, OutlinePerMotion) {
  const auto path = find_data_file("examples/walk_and_wave.bvh");
  ASSERT_FALSE(path.empty());
  const Poses poses = testing::load_poses(path);
  const BodyAnalysis body = analyze_body(poses);
  const SnapshotTree tree = build_snapshot_tree(poses, body);
  const Layout layout = load_layout("letter-landscape");
  PlanRequest all;
  all.mode = PlanRequest::Mode::kPanels;
  all.panels = tree.leaf_count();
  const PageLayout many = plan_pages(tree, layout.geometry, all);
  const PageLayout few = plan_pages(tree, layout.geometry, PlanRequest{});
  ASSERT_GE(many.pages.size(), 2u);
  const std::vector<ComicSection> sections{{&poses, &body.body, &tree, &many, "all leaves"},
                                           {&poses, &body.body, &tree, &few, ""}};
  const ComicDocument document = make_comic_document(sections, layout, "Two comics");
  EXPECT_EQ(document.pages.size(), many.pages.size() + few.pages.size());
  int top = 0;
  for (const OutlineEntry& entry : document.outline) top += entry.parent < 0;
  EXPECT_EQ(top, 2);
  EXPECT_EQ(document.outline.front().label, "all leaves");

  RenderOptions options;
  const testing::PdfInfo info = testing::read_pdf(
      render_comics(sections, layout, load_template("classic"), "Two comics", options));
  EXPECT_EQ(info.pages.size(), document.pages.size());
  ASSERT_GE(info.outline.size(), 3u);
  EXPECT_EQ(info.outline[0], "all leaves");
  EXPECT_TRUE(info.outline[1].starts_with("page 1: frames 0")) << info.outline[1];
  EXPECT_EQ(info.outline.back(), "walk_and_wave");
}

}  // namespace
}  // namespace dyncomic
