#include "dyncomic/render/shaped_text.h"

#include <gtest/gtest.h>

#include "dyncomic/common/error.h"
#include "dyncomic/layout/resources.h"

#include "support/shared_data.h"

namespace dyncomic {
namespace {

const FontFace& comic_neue() {
  return load_font_face(
      find_data_file(testing::project_data_dirs(), "fonts/comic-neue/ComicNeue-Regular.otf")
          .string());
}

TEST(ShapeLine, LatinInTheShippedFont) {
  const ShapedLine line = shape_line(
      "frames 12\xE2\x80\x93"
      "240",
      comic_neue(), 10, TextOrigin::file("test"));
  ASSERT_EQ(line.runs.size(), 1u);
  EXPECT_EQ(line.runs[0].face, &comic_neue());
  EXPECT_EQ(line.runs[0].glyphs.size(), 13u);
  EXPECT_GT(line.width, 30);
  EXPECT_LT(line.width, 80);
  for (const cairo_glyph_t& g : line.runs[0].glyphs) EXPECT_NE(g.index, 0u) << "a missing glyph";
  // Widths scale with size: nothing is hinted.
  EXPECT_NEAR(shape_line("frames", comic_neue(), 20, TextOrigin::file("test")).width,
              2 * shape_line("frames", comic_neue(), 10, TextOrigin::file("test")).width, 1e-9);
  EXPECT_NEAR(measure_line("frames", comic_neue(), TextOrigin::file("test")) * 10,
              shape_line("frames", comic_neue(), 10, TextOrigin::file("test")).width, 1e-9);
}

// Clusters cover every byte and every glyph, as Cairo's text layer needs.
TEST(ShapeLine, ClustersCoverTheText) {
  const ShapedLine line =
      shape_line("office \xC3\xA9t\xC3\xA9", comic_neue(), 10, TextOrigin::file("test"));
  for (const GlyphRun& run : line.runs) {
    int bytes = 0, glyphs = 0;
    for (const cairo_text_cluster_t& c : run.clusters) {
      bytes += c.num_bytes;
      glyphs += c.num_glyphs;
    }
    EXPECT_EQ(bytes, static_cast<int>(run.utf8.size()));
    EXPECT_EQ(glyphs, static_cast<int>(run.glyphs.size()));
  }
}

// Japanese is not in Comic Neue: it comes from a system font through
// fontconfig (Noto Sans CJK on Debian with fonts-noto-cjk), never as boxes.
TEST(ShapeLine, FallsBackForJapanese) {
  const ShapedLine line =
      shape_line("Walk \xE6\xAD\xA9\xE3\x81\x8F", comic_neue(), 10, TextOrigin::file("test"));
  ASSERT_EQ(line.runs.size(), 2u);
  EXPECT_EQ(line.runs[0].face, &comic_neue());
  EXPECT_NE(line.runs[1].face, &comic_neue());
  EXPECT_EQ(line.runs[1].utf8, "\xE6\xAD\xA9\xE3\x81\x8F");
  for (const GlyphRun& run : line.runs)
    for (const cairo_glyph_t& g : run.glyphs) EXPECT_NE(g.index, 0u);
  // The space stays with the Latin run.
  EXPECT_EQ(line.runs[0].utf8, "Walk ");
}

// A character no installed font has fails with a clear message naming it
// and where the text came from.
TEST(ShapeLine, MissingGlyphIsAnError) {
  // U+F0000: Supplementary Private Use Area-A, in no font anyone ships.
  try {
    shape_line("A\xF3\xB0\x80\x80", comic_neue(), 10, TextOrigin::field("title"));
    FAIL() << "no error";
  } catch (const RequestError& e) {
    EXPECT_EQ(e.field(), "title");
    EXPECT_TRUE(e.message().starts_with("no installed font has a glyph for U+F0000"))
        << e.message();
  }
  // Text from a file: an InputError at the file.
  EXPECT_THROW(shape_line("\xF3\xB0\x80\x80", comic_neue(), 10, TextOrigin::file("a.xml")),
               InputError);
}

TEST(ShapeLine, InvalidUtf8BecomesReplacementCharacter) {
  const ShapedLine line = shape_line(
      "a\xFF"
      "b",
      comic_neue(), 10, TextOrigin::file("test"));
  std::string text;
  for (const GlyphRun& run : line.runs) text += run.utf8;
  EXPECT_EQ(text,
            "a\xEF\xBF\xBD"
            "b");
}

}  // namespace
}  // namespace dyncomic
