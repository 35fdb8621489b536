#include "dyncomic/layout/color.h"

#include <gtest/gtest.h>

namespace dyncomic {
namespace {

TEST(ParseColor, HexForms) {
  EXPECT_EQ(parse_color("#fff"), (Color{1, 1, 1, 1}));
  EXPECT_EQ(parse_color("#000000"), (Color{0, 0, 0, 1}));
  const auto c = parse_color("#FF800080");
  ASSERT_TRUE(c);
  EXPECT_DOUBLE_EQ(c->r, 1.0);
  EXPECT_NEAR(c->g, 128 / 255.0, 1e-12);
  EXPECT_DOUBLE_EQ(c->b, 0.0);
  EXPECT_NEAR(c->a, 128 / 255.0, 1e-12);
  EXPECT_EQ(parse_color("transparent"), (Color{0, 0, 0, 0}));
}

TEST(ParseColor, RejectsOthers) {
  for (const char* text : {"", "#", "#ff", "#fffff", "#ggg", "red", "#123456789", "fff"}) {
    SCOPED_TRACE(text);
    EXPECT_FALSE(parse_color(text));
  }
}

TEST(Mix, Endpoints) {
  const Color a{0, 0, 0, 1}, b{1, 0.5, 0, 1};
  EXPECT_EQ(mix(a, b, 0), a);
  EXPECT_EQ(mix(a, b, 1), b);
  EXPECT_DOUBLE_EQ(mix(a, b, 0.5).r, 0.5);
}

}  // namespace
}  // namespace dyncomic
