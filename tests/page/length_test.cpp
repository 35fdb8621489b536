#include "dyncomic/page/length.h"

#include <gtest/gtest.h>

#include "dyncomic/common/error.h"

namespace dyncomic {
namespace {

TEST(Length, UnitsConvertToPoints) {
  const struct {
    const char* text;
    double points;
  } cases[] = {{"72pt", 72},
               {"1in", 72},
               {"11in", 792},
               {"25.4mm", 72},
               {"2.54cm", 72},
               {"96px", 72},
               {"297mm", 841.88976377952759},
               {"612PT", 612},
               {" 10 mm ", 28.346456692913385},
               {"+3pt", 3},
               {"0mm", 0},
               {".5in", 36},
               {"1e2pt", 100}};
  for (const auto& c : cases) {
    SCOPED_TRACE(c.text);
    const auto points = parse_length(c.text);
    ASSERT_TRUE(points.has_value());
    EXPECT_NEAR(*points, c.points, 1e-9);
  }
}

TEST(Length, RefusesWhatIsNoLength) {
  for (const char* text : {"", "mm", "210", "12qq", "-3mm", "1.2.3mm", "nanmm", "infpt", "3 m m",
                           "3mmm", "x3mm", "1e308mm" /* finite, but not in points */}) {
    SCOPED_TRACE(text);
    EXPECT_FALSE(parse_length(text).has_value());
  }
}

TEST(Length, ProblemsQuoteTheTextAndSayWhatWasExpected) {
  EXPECT_EQ(length_problem("12qq"),
            "'12qq' is no length (expected a number with a unit: mm, cm, in, pt, px, such as "
            "210mm or 8.5in)");
  EXPECT_EQ(points_text(12.5), "12.5 pt");
}

TEST(PageSize, NamesAndDimensions) {
  const struct {
    const char* text;
    double width, height;
  } cases[] = {{"A4", 595.27559055118104, 841.88976377952759},
               {"a4", 595.27559055118104, 841.88976377952759},
               {"A4-landscape", 841.88976377952759, 595.27559055118104},
               {"Letter", 612, 792},
               {"A3", 841.88976377952759, 1190.5511811023621},
               {"210mmx297mm", 595.27559055118104, 841.88976377952759},
               {"8.5in x 11in", 612, 792},
               {"612ptX792pt", 612, 792}};
  for (const auto& c : cases) {
    SCOPED_TRACE(c.text);
    const PageSize size = parse_page_size(c.text);
    EXPECT_NEAR(size.width, c.width, 1e-9);
    EXPECT_NEAR(size.height, c.height, 1e-9);
  }
}

TEST(PageSize, ErrorsSayWhatIsWrong) {
  const struct {
    const char* text;
    const char* message;
  } cases[] = {
      {"A9",
       "'A9' is no page size (expected WIDTHxHEIGHT with units, such as 210mmx297mm, "
       "or a name: A3, A4, A5, A6, B4, B5, Letter, Legal, Tabloid, Comic, optionally "
       "-landscape)"},
      {"210x297",
       "'210x297': the width '210' is no length (expected a number with a "
       "unit: mm, cm, in, pt, px, such as 210mmx297mm)"},
      {"210mmx",
       "'210mmx': the height '' is no length (expected a number with a unit: mm, "
       "cm, in, pt, px, such as 210mmx297mm)"},
      {"0mmx297mm", "'0mmx297mm': the width must be more than 0"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.text);
    try {
      parse_page_size(c.text);
      ADD_FAILURE() << "no error";
    } catch (const RequestError& e) {
      EXPECT_EQ(e.field(), "page_size");
      EXPECT_EQ(e.message(), c.message);
    }
  }
}

}  // namespace
}  // namespace dyncomic
