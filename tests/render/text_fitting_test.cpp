#include "dyncomic/render/text_fitting.h"

#include <gtest/gtest.h>

namespace dyncomic {
namespace {

// Every character half an em wide (a monospaced face): a string of n
// characters is n / 2 pt wide at 1 pt. Counts code points, not bytes.
double half_em(std::string_view s) {
  double n = 0;
  for (const char c : s) n += (static_cast<unsigned char>(c) & 0xC0) != 0x80;
  return n / 2;
}

struct Case {
  const char* name;
  const char* text;
  TextBox box;
  double size;
  std::vector<std::string> lines;
  bool truncated;
};

TEST(FitText, Table) {
  // Box 40 pt wide: at 8 pt a line holds 10 characters, at 4 pt 20.
  const TextBox box{40, 20, 8, 4, 1.25};
  const Case cases[] = {
      {"fits at full size", "frames 1", box, 8, {"frames 1"}, false},
      {"wraps at spaces", "frames 12 to 240", box, 8, {"frames 12", "to 240"}, false},
      {"explicit line break", "a\nb", box, 8, {"a", "b"}, false},
      // Three lines do not fit 20 pt at 8 pt (30 pt); at 6.75 pt a line holds
      // 11 characters and two lines are 16.9 pt high.
      {"shrinks to fit", "abcdefghij abcdefghij", box, 8, {"abcdefghij", "abcdefghij"}, false},
      {"shrinks more", "abcdefghijk abcdefghijk", box, 7.25, {"abcdefghijk", "abcdefghijk"}, false},
      // A word too long for a line is cut between characters: at 5.25 pt a
      // line holds 15 characters, and three lines are 19.7 pt high.
      {"cuts a long word",
       "abcdefghijklmnopqrstuvwxyz0123456789ABCD",
       box,
       5.25,
       {"abcdefghijklmno", "pqrstuvwxyz0123", "456789ABCD"},
       false},
      // Too much text: five lines at 4 pt are 25 pt high; the four that fit
      // are kept, the last ending in "…" (20 characters, just 40 pt).
      {"truncates with ellipsis",
       "aaaa bbbb cccc dddd eeee ffff gggg hhhh iiii jjjj kkkk llll mmmm nnnn oooo pppp qqqq",
       box,
       4,
       {"aaaa bbbb cccc dddd", "eeee ffff gggg hhhh", "iiii jjjj kkkk llll",
        "mmmm nnnn oooo pppp\xE2\x80\xA6"},
       true},
      // CJK breaks between any two characters.
      {"breaks CJK",
       "\xE6\xAD\xA9\xE3\x81\x8F\xE6\xAD\xA9\xE3\x81\x8F\xE6\xAD\xA9\xE3\x81\x8F\xE6\xAD\xA9\xE3"
       "\x81\x8F\xE6\xAD\xA9\xE3\x81\x8F\xE6\xAD\xA9",
       box,
       8,
       {"\xE6\xAD\xA9\xE3\x81\x8F\xE6\xAD\xA9\xE3\x81\x8F\xE6\xAD\xA9\xE3\x81\x8F\xE6\xAD\xA9\xE3"
        "\x81\x8F\xE6\xAD\xA9\xE3\x81\x8F",
        "\xE6\xAD\xA9"},
       false},
      {"empty", "", box, 8, {""}, false},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const FittedText fitted = fit_text(c.text, c.box, half_em);
    EXPECT_DOUBLE_EQ(fitted.size, c.size);
    EXPECT_EQ(fitted.lines, c.lines);
    EXPECT_EQ(fitted.truncated, c.truncated);
  }
}

// Whatever the text, the result stays inside the box (the caption never
// overlaps a neighbour).
TEST(FitText, AlwaysInsideTheBox) {
  std::string text;
  for (int n = 0; n < 120; ++n) {
    text += static_cast<char>('a' + n % 26);
    if (n % 7 == 3) text += ' ';
    for (const double width : {8.0, 25.0, 61.0}) {
      for (const double height : {3.0, 9.0, 30.0}) {
        const TextBox box{width, height, 7, 4.5, 1.15};
        const FittedText fitted = fit_text(text, box, half_em);
        SCOPED_TRACE(text + " in " + std::to_string(width) + "x" + std::to_string(height));
        ASSERT_FALSE(fitted.lines.empty());
        EXPECT_LE(static_cast<double>(fitted.lines.size()) * fitted.size * box.line_spacing,
                  height + 1e-9);
        for (const std::string& line : fitted.lines) {
          // A single character wider than the box is the one exception (kept, clipped).
          if (half_em(line) > 1) {
            EXPECT_LE(half_em(line) * fitted.size, width + 1e-9) << line;
          }
        }
      }
    }
  }
}

}  // namespace
}  // namespace dyncomic
