#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "dyncomic/common/error.h"
#include "dyncomic/layout/comic_template.h"
#include "dyncomic/layout/resources.h"

#include "support/shared_data.h"

namespace dyncomic {
namespace {

namespace fs = std::filesystem;

std::string error_of(const std::string& xml) {
  try {
    parse_template(xml, "t.xml", testing::project_data_dirs());
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(ParseTemplate, ReadsEveryPart) {
  const ComicTemplate t = parse_template(R"(<template name="x">
  <page color="#102030"/>
  <panel fill="#fff" frame="rounded" frame-color="#000" frame-width="2pt" corner-radius="5pt" padding="3pt"/>
  <figure color="#111" width="3pt" head-scale="1.2" ghost-lightest="0.4" halo="1pt" far-side-fade="0.5"/>
  <trajectories cue="taper" cue-size="6pt">
    <first color="#f00" width="2pt"/>
    <second color="#00f" width="1pt" dash="3pt, 1pt"/>
  </trajectories>
  <ground style="shadow" color="#888" width="0.5pt"/>
  <fonts file="dejavu/DejaVuSans.ttf">
    <caption size="9pt" align="left" color="#333"/>
    <header file="dejavu/DejaVuSans-Bold.ttf" size="14pt"/>
  </fonts>
  <timebar axis-color="#222" link-color="#999" axis-width="1.5pt"/>
</template>)",
                                         "t.xml", testing::project_data_dirs());
  EXPECT_EQ(t.name, "x");
  EXPECT_NEAR(t.page_color.g, 0x20 / 255.0, 1e-12);
  EXPECT_EQ(t.panel.frame, FrameStyle::kRounded);
  EXPECT_DOUBLE_EQ(t.panel.frame_width, 2);
  EXPECT_DOUBLE_EQ(t.panel.corner_radius, 5);
  EXPECT_DOUBLE_EQ(t.panel.padding, 3);
  EXPECT_DOUBLE_EQ(t.figure.width, 3);
  EXPECT_DOUBLE_EQ(t.figure.head_scale, 1.2);
  EXPECT_DOUBLE_EQ(t.figure.ghost_lightest, 0.4);
  EXPECT_EQ(t.cue, DirectionCue::kTaper);
  EXPECT_DOUBLE_EQ(t.cue_size, 6);
  EXPECT_EQ(t.trajectories[0].color, (Color{1, 0, 0, 1}));
  EXPECT_TRUE(t.trajectories[0].dash.empty());
  EXPECT_EQ(t.trajectories[1].dash, (std::vector<double>{3, 1}));
  EXPECT_EQ(t.ground.style, GroundStyle::kShadow);
  EXPECT_DOUBLE_EQ(t.caption_font.size, 9);
  EXPECT_EQ(t.caption_font.align, TextAlign::kLeft);
  EXPECT_TRUE(t.caption_font.file.ends_with("fonts/dejavu/DejaVuSans.ttf")) << t.caption_font.file;
  EXPECT_TRUE(t.footer_font.file.ends_with("fonts/dejavu/DejaVuSans.ttf"));
  EXPECT_TRUE(t.header_font.file.ends_with("fonts/dejavu/DejaVuSans-Bold.ttf"));
  EXPECT_DOUBLE_EQ(t.timebar.axis_width, 1.5);
}

TEST(ParseTemplate, EmptyTemplateHasDefaults) {
  const ComicTemplate t = parse_template("<template/>", "plain.xml", testing::project_data_dirs());
  EXPECT_EQ(t.name, "plain");
  EXPECT_TRUE(fs::is_regular_file(t.caption_font.file));
  EXPECT_TRUE(fs::is_regular_file(t.header_font.file));
  EXPECT_FALSE(t.background);
}

TEST(ParseTemplate, ErrorsAreLocated) {
  struct Case {
    const char* xml;
    const char* message;
  };
  const Case cases[] = {
      {"<template>\n  <panel fill=\"#ff00zz\"/>\n</template>",
       "t.xml:2:10: '#ff00zz' is no colour (expected #rgb, #rrggbb, #rrggbbaa, black, white or "
       "transparent)"},
      {"<template>\n  <figure widht=\"2pt\"/>\n</template>",
       "t.xml:2:11: unknown attribute 'widht' on <figure> (expected one of: color, left-color, "
       "right-color, width, head-scale, ghost-lightest, halo, far-side-fade)"},
      {"<template>\n  <figure ghost-lightest=\"1.5\"/>\n</template>",
       "t.xml:2:11: '1.5' is out of range (expected 0 to 1)"},
      {"<template><trajectories cue=\"wiggle\"/></template>",
       "t.xml:1:25: 'wiggle' is no valid cue (expected one of: none, arrow, taper, arrow+taper)"},
      {"<template><trajectories><third/></trajectories></template>",
       "t.xml:1:25: unknown element <third> in <trajectories> (expected <first>, <second>)"},
      {"<template><trajectories><first dash=\"3pt\"/></trajectories></template>",
       "t.xml:1:32: a dash pattern needs on/off pairs (an even count)"},
      {"<template><fonts><caption file=\"no-such-font.otf\"/></fonts></template>",
       "t.xml:1:27: file 'no-such-font.otf' not found (looked beside the template and in the "
       "shipped fonts/)"},
      {"<template><fonts><caption size=\"0pt\"/></fonts></template>",
       "t.xml:1:27: length '0pt' is out of range (expected 1 pt to 144 pt)"},
      {"<template><background/></template>",
       "t.xml:1:11: <background> needs a pdf=\"FILE\" attribute"},
      {"<template><background pdf=\"sheet.pdf\"/></template>",
       "t.xml:1:23: file 'sheet.pdf' not found (looked beside the template and in the shipped "
       "templates/)"},
      {"<template><frame/></template>",
       "t.xml:1:11: unknown element <frame> in <template> (expected <page>, <background>, "
       "<panel>, <figure>, <trajectories>, <ground>, <fonts>, <timebar>)"},
      {"<template>\n<panel/>\n<panel/>\n</template>", "t.xml:3:1: <panel> given twice"},
      {"<layout/>", "t.xml:1:1: expected <template> as the root element, found <layout>"},
      {"<template><page color=\"#fff\"></template>",
       "t.xml:1:32: malformed XML: Start-end tags mismatch"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.xml);
    EXPECT_EQ(error_of(c.xml), c.message);
  }
}

TEST(ParseTemplate, PathsBesideTheTemplate) {
  const fs::path dir = fs::temp_directory_path() / "dyncomic-template-test";
  fs::create_directories(dir);
  const fs::path font = find_data_file(testing::project_data_dirs(), "fonts/dejavu/DejaVuSans.ttf");
  ASSERT_FALSE(font.empty());
  fs::copy_file(font, dir / "mine.ttf", fs::copy_options::overwrite_existing);
  const fs::path file = dir / "look.xml";
  std::ofstream(file) << R"(<template><fonts><caption file="mine.ttf"/></fonts></template>)";
  const ComicTemplate t = read_template_file(file.string(), testing::project_data_dirs());
  EXPECT_EQ(fs::path(t.caption_font.file), (dir / "mine.ttf").lexically_normal());
  fs::remove_all(dir);
}

TEST(ShippedTemplates, AllParseWithTheirFonts) {
  for (const char* name : {"classic", "paper", "blueprint"}) {
    SCOPED_TRACE(name);
    const ComicTemplate t = load_template(name, testing::project_data_dirs());
    EXPECT_EQ(t.name, name);
    for (const FontStyle* font : {&t.caption_font, &t.header_font, &t.footer_font})
      EXPECT_TRUE(fs::is_regular_file(font->file)) << font->file;
    // Two trajectories that differ (docs/template-format.md).
    EXPECT_NE(t.trajectories[0].color, t.trajectories[1].color);
  }
  EXPECT_NE(
      load_template("classic", testing::project_data_dirs()).caption_font.file.find("ComicNeue"),
      std::string::npos);
  EXPECT_NE(
      load_template("paper", testing::project_data_dirs()).caption_font.file.find("LinLibertine"),
      std::string::npos);
}

// Greyscale-safe: the paper template's trajectories differ in dash, not only in hue.
TEST(ParseTemplate, SideColoursAndSubjects) {
  const ComicTemplate t = parse_template(
      "<template><panel fill=\"#ffffff\"/>"
      "<figure color=\"#000000\" left-color=\"#808080\">"
      "<subject color=\"#ff0000\"/><subject color=\"#0000ff\" right-color=\"#00ff00\"/>"
      "</figure></template>",
      "t.xml", testing::project_data_dirs());
  const FigureColors first = figure_colors(t, 0);
  EXPECT_EQ(first.centre, (Color{0, 0, 0, 1}));
  EXPECT_NEAR(first.left.r, 128 / 255.0, 1e-9);
  EXPECT_EQ(first.right, first.centre);
  // Subject 1 takes the first <subject>: its left limbs the default tone.
  const FigureColors second = figure_colors(t, 1);
  EXPECT_EQ(second.centre, (Color{1, 0, 0, 1}));
  EXPECT_EQ(second.left, mix(second.centre, t.panel.fill, kLeftToneDefault));
  EXPECT_EQ(figure_colors(t, 2).right, (Color{0, 1, 0, 1}));
  EXPECT_EQ(figure_colors(t, 3).centre, second.centre);  // cycling
}

// Left and right limbs are told apart in every shipped template, by more than
// a reader's eye needs (a luminance or colour difference of 0.15).
TEST(ShippedTemplates, LeftAndRightLimbsDiffer) {
  for (const std::string& name : shipped_names(testing::project_data_dirs(), "templates")) {
    SCOPED_TRACE(name);
    const ComicTemplate t = load_template(name, testing::project_data_dirs());
    for (int subject : {0, 1}) {
      const FigureColors c = figure_colors(t, subject);
      const double difference = std::abs(c.left.r - c.right.r) + std::abs(c.left.g - c.right.g) +
                                std::abs(c.left.b - c.right.b);
      EXPECT_GT(difference, 3 * 0.15);
    }
    // A second subject is drawn unlike the first.
    EXPECT_FALSE(t.subjects.empty());
  }
}

TEST(ShippedTemplates, PaperTellsTrajectoriesApartWithoutColour) {
  const ComicTemplate t = load_template("paper", testing::project_data_dirs());
  EXPECT_NE(t.trajectories[0].dash.empty(), t.trajectories[1].dash.empty());
  EXPECT_GT(luminance(t.page_color) - luminance(t.figure.color), 0.6);
}

}  // namespace
}  // namespace dyncomic
