#include "dyncomic/common/text_location.h"

#include <gtest/gtest.h>

namespace dyncomic {
namespace {

TEST(TextLocation, CountsLinesEndedByLfCrlfAndLoneCr) {
  const std::string_view text = "ab\ncd\r\nef\rgh";
  struct Case {
    std::size_t offset;
    int line, column;
  } cases[] = {{0, 1, 1}, {1, 1, 2}, {3, 2, 1}, {5, 2, 3}, {7, 3, 1}, {10, 4, 1}, {11, 4, 2}};
  for (const auto& c : cases) {
    SCOPED_TRACE(c.offset);
    const auto where = location_at(text, c.offset, "f.bvh");
    EXPECT_EQ(where.line, c.line);
    EXPECT_EQ(where.column, c.column);
  }
}

TEST(TextLocation, FormatsFileLineColumn) {
  EXPECT_EQ((SourceLocation{"a.bvh", 3, 7}).to_string(), "a.bvh:3:7");
  EXPECT_EQ((SourceLocation{"a.bvh", 3, 0}).to_string(), "a.bvh:3");
  EXPECT_EQ((SourceLocation{"a.bvh", 0, 0}).to_string(), "a.bvh");
  const InputError error({"a.bvh", 2, 5}, "expected a number");
  EXPECT_STREQ(error.what(), "a.bvh:2:5: expected a number");
}

}  // namespace
}  // namespace dyncomic
