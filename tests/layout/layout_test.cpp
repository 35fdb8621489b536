#include "dyncomic/layout/layout.h"

#include <string>

#include <gtest/gtest.h>

#include "dyncomic/common/error.h"
#include "dyncomic/layout/resources.h"

#include "support/shared_data.h"

namespace dyncomic {
namespace {

constexpr double kMm = 72.0 / 25.4;

std::string error_of(const std::string& xml) {
  try {
    parse_layout(xml, "t.xml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(ParseLayout, ReadsEveryPart) {
  const Layout layout = parse_layout(R"(<?xml version="1.0"?>
<layout name="test" description="a test">
  <page size="a5" orientation="landscape" bleed="3mm"/>
  <margins all="10mm" left="15mm"/>
  <panels height="30mm" gutter="2mm" row-gutter="3mm" rows="2"/>
  <caption height="5mm" text="{frames}"/>
  <header height="8mm"><left>{title}</left><right>p. {page}</right></header>
  <footer height="5mm"><center>{file}</center></footer>
</layout>)",
                                     "t.xml");
  EXPECT_EQ(layout.name, "test");
  EXPECT_EQ(layout.description, "a test");
  const PageGeometry& g = layout.geometry;
  EXPECT_NEAR(g.width, 210 * kMm, 1e-9);
  EXPECT_NEAR(g.height, 148 * kMm, 1e-9);
  EXPECT_NEAR(layout.bleed, 3 * kMm, 1e-9);
  EXPECT_NEAR(layout.media_width(), 216 * kMm, 1e-9);
  EXPECT_NEAR(g.margin_top, 10 * kMm, 1e-9);
  EXPECT_NEAR(g.margin_left, 15 * kMm, 1e-9);
  EXPECT_NEAR(g.panel_height, 30 * kMm, 1e-9);
  EXPECT_NEAR(g.gutter, 2 * kMm, 1e-9);
  EXPECT_NEAR(g.row_gutter, 3 * kMm, 1e-9);
  EXPECT_EQ(g.rows_per_page, 2);
  EXPECT_NEAR(g.caption_height, 5 * kMm, 1e-9);
  EXPECT_NEAR(g.header_height, 8 * kMm, 1e-9);
  EXPECT_NEAR(g.footer_height, 5 * kMm, 1e-9);
  EXPECT_EQ(layout.caption, "{frames}");
  EXPECT_EQ(layout.header.left, "{title}");
  EXPECT_EQ(layout.header.right, "p. {page}");
  EXPECT_EQ(layout.footer.center, "{file}");
  EXPECT_TRUE(layout.footer.left.empty());
}

TEST(ParseLayout, ExplicitSizeAndDefaults) {
  const Layout layout =
      parse_layout(R"(<layout><page width="8in" height="4in"/></layout>)", "dir/strip.xml");
  EXPECT_EQ(layout.name, "strip");  // from the file name
  EXPECT_DOUBLE_EQ(layout.geometry.width, 576);
  EXPECT_DOUBLE_EQ(layout.geometry.height, 288);
  EXPECT_EQ(layout.geometry.rows_per_page, 0);
  EXPECT_TRUE(layout.header.empty());
  EXPECT_DOUBLE_EQ(layout.geometry.header_height, 0);
}

TEST(ParseLayout, SizeAsWidthByHeight) {
  const Layout layout = parse_layout(R"(<layout><page size="200mmx100mm"/></layout>)", "t.xml");
  EXPECT_NEAR(layout.geometry.width, 200 * kMm, 1e-9);
  EXPECT_NEAR(layout.geometry.height, 100 * kMm, 1e-9);
}

TEST(ParseLayout, OrientationSwapsGivenSides) {
  const Layout portrait = parse_layout(
      R"(<layout><page width="11in" height="8.5in" orientation="portrait"/></layout>)", "t.xml");
  EXPECT_DOUBLE_EQ(portrait.geometry.width, 612);
  EXPECT_DOUBLE_EQ(portrait.geometry.height, 792);
}

// Every malformed layout names the file, the line and the column of the offending text.
TEST(ParseLayout, ErrorsAreLocated) {
  struct Case {
    const char* xml;
    const char* message;
  };
  const Case cases[] = {
      {"<layout>\n  <page size=\"A4\">\n</layout>",
       "t.xml:3:3: malformed XML: Start-end tags mismatch"},
      {"<layout>\n  <pages/>\n</layout>",
       "t.xml:2:3: unknown element <pages> in <layout> (expected <page>, <margins>, <panels>, "
       "<caption>, <header>, <footer>, <floor-map>)"},
      {"<layout>\n  <page size=\"A4\" colour=\"red\"/>\n</layout>",
       "t.xml:2:19: unknown attribute 'colour' on <page> (expected one of: size, width, height, "
       "orientation, bleed, crop-marks, reading)"},
      {"<layout>\n<margins top=\"12\"/></layout>",
       "t.xml:2:10: '12' is no length (expected a number with a unit: mm, cm, in, pt, px)"},
      {"<layout>\n<margins top=\"-3mm\"/></layout>",
       "t.xml:2:10: '-3mm' is no length (expected a number with a unit: mm, cm, in, pt, px)"},
      {"<layout><page size=\"A7\"/></layout>",
       "t.xml:1:15: 'A7' is no page size (expected WIDTHxHEIGHT with units, such as 210mmx297mm, "
       "or a name: A3, A4, A5, A6, B4, B5, Letter, Legal, Tabloid, Comic, optionally -landscape)"},
      {"<layout><page size=\"A4\" width=\"3in\"/></layout>",
       "t.xml:1:15: give either size or width and height, not both"},
      {"<layout><page width=\"3in\"/></layout>", "t.xml:1:9: <page> has a width but no height"},
      {"<layout><page size=\"A4\" orientation=\"sideways\"/></layout>",
       "t.xml:1:25: 'sideways' is no valid orientation (expected one of: portrait, landscape)"},
      {"<layout><panels rows=\"many\"/></layout>", "t.xml:1:17: 'many' is no whole number"},
      {"<layout><panels rows=\"0\"/></layout>",
       "t.xml:1:17: '0' is out of range (expected 1 to 1000)"},
      {"<layout><panels height=\"300mm\"/></layout>",
       "t.xml:1:1: one row (panel height + caption band = 864 pt) does not fit the 769 pt left "
       "between margins, header and footer"},
      {"<layout><panels height=\"60mm\" rows=\"5\"/></layout>",
       "t.xml:1:1: 5 rows per page need 960.394 pt but the page has 769.89 pt inside its margins"},
      {"<layout><panels height=\"40mm\" max-height=\"30mm\"/></layout>",
       "t.xml:1:31: the largest panel height must be at least the panel height"},
      {"<layout><floor-map position=\"footer\"/></layout>",
       "t.xml:1:20: 'footer' is no valid position (expected one of: header, none)"},
      {"<layout><floor-map height=\"5mm\"/></layout>",
       "t.xml:1:20: length '5mm' is out of range (expected 56.6929 pt to 14400 pt)"},
      {"<template/>", "t.xml:1:1: expected <layout> as the root element, found <template>"},
      {"<layout><page/><page/></layout>", "t.xml:1:16: <page> given twice"},
      {"<layout><page>A4</page></layout>", "t.xml:1:9: unexpected text 'A4' in <page>"},
      {"<layout><header><left>{title}<b/></left></header></layout>",
       "t.xml:1:30: unknown element <b> in <left> (it takes no elements)"},
      {"", "t.xml:1:1: malformed XML: No document element found"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.xml);
    EXPECT_EQ(error_of(c.xml), c.message);
  }
}

TEST(ParseLayout, PanelHeightRangeAndFloorMap) {
  const Layout layout = parse_layout(
      "<layout><panels height=\"40mm\" max-height=\"120mm\"/>"
      "<floor-map position=\"header\" width=\"48mm\" height=\"30mm\"/></layout>",
      "t.xml");
  EXPECT_NEAR(layout.geometry.panel_height, 40 * 72 / 25.4, 1e-9);
  EXPECT_NEAR(layout.geometry.panel_height_max, 120 * 72 / 25.4, 1e-9);
  EXPECT_TRUE(layout.geometry.panel_height_varies());
  EXPECT_EQ(layout.floor_map.position, FloorMapPlace::Position::kHeader);
  EXPECT_NEAR(layout.floor_map.width, 48 * 72 / 25.4, 1e-9);
  EXPECT_NEAR(layout.floor_map.height, 30 * 72 / 25.4, 1e-9);
  // Without them: a fixed height, no floor map.
  const Layout plain = parse_layout("<layout/>", "t.xml");
  EXPECT_FALSE(plain.geometry.panel_height_varies());
  EXPECT_EQ(plain.floor_map.position, FloorMapPlace::Position::kNone);
}

TEST(ReadLayoutFile, MissingFile) {
  try {
    read_layout_file("/nonexistent/dir/x.xml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/dir/x.xml: cannot open: No such file or directory");
  }
}

// The shipped layouts (docs/layout-format.md): sizes as their names say.
TEST(ShippedLayouts, SizesAndBands) {
  struct Case {
    const char* name;
    double width, height;  // media (trim + bleed), points
    int rows;              // 0: auto
  };
  const Case cases[] = {
      {"a4-storyboard", 210 * kMm, 297 * kMm, 0},
      {"letter-landscape", 792, 612, 0},
      {"figure-strip", 180 * kMm, 40 * kMm, 1},
      {"comic-book", (6.625 + 0.25) * 72, (10.25 + 0.25) * 72, 0},
      {"manga", 182 * kMm, 257 * kMm, 0},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const Layout layout = load_layout(c.name, testing::project_data_dirs());
    EXPECT_EQ(layout.name, c.name);
    EXPECT_NEAR(layout.media_width(), c.width, 1e-6);
    EXPECT_NEAR(layout.media_height(), c.height, 1e-6);
    EXPECT_EQ(layout.geometry.rows_per_page, c.rows);
    EXPECT_FALSE(layout.caption.empty());
  }
  EXPECT_GT(load_layout("a4-storyboard", testing::project_data_dirs()).geometry.height,
            load_layout("a4-storyboard", testing::project_data_dirs()).geometry.width);
  EXPECT_GT(load_layout("letter-landscape", testing::project_data_dirs()).geometry.width,
            load_layout("letter-landscape", testing::project_data_dirs()).geometry.height);
  EXPECT_TRUE(load_layout("figure-strip", testing::project_data_dirs()).header.empty());
  EXPECT_TRUE(load_layout("manga", testing::project_data_dirs()).geometry.right_to_left);
  EXPECT_FALSE(load_layout("a4-storyboard", testing::project_data_dirs()).geometry.right_to_left);
  // The storyboard layouts number their panels and show their timecode.
  for (const char* name : {"a4-storyboard", "letter-landscape", "manga"}) {
    const std::string caption = load_layout(name, testing::project_data_dirs()).caption;
    EXPECT_NE(caption.find("{panel}"), std::string::npos) << name;
    EXPECT_NE(caption.find("{timecode}"), std::string::npos) << name;
    EXPECT_NE(caption.find("{note}"), std::string::npos) << name;
  }
}

TEST(Layout, CropMarksAndReadingDirection) {
  const Layout marked = parse_layout(
      "<layout><page size=\"Comic\" bleed=\"9pt\" crop-marks=\"true\" reading=\"rtl\"/></layout>",
      "m.xml");
  EXPECT_TRUE(marked.crop_marks);
  EXPECT_TRUE(marked.geometry.right_to_left);
  EXPECT_DOUBLE_EQ(marked.mark_space(), kCropMarkSpace);
  EXPECT_DOUBLE_EQ(marked.media_width(), marked.geometry.width + 2 * (9 + kCropMarkSpace));
  const Layout plain =
      parse_layout("<layout><page size=\"A4\" crop-marks=\"false\"/></layout>", "p.xml");
  EXPECT_FALSE(plain.crop_marks);
  EXPECT_DOUBLE_EQ(plain.media_width(), plain.geometry.width);
  try {
    parse_layout("<layout><page reading=\"ttb\"/></layout>", "r.xml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "r.xml:1:15: 'ttb' is no valid reading (expected one of: ltr, rtl)");
  }
}

}  // namespace
}  // namespace dyncomic
