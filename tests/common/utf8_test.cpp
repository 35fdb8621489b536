// Text that leaves the program is valid UTF-8: invalid sequences and the
// controls XML cannot hold become U+FFFD, one per byte.
#include "dyncomic/common/utf8.h"

#include <string>

#include <gtest/gtest.h>

namespace dyncomic {
namespace {

const std::string kFffd = "\xEF\xBF\xBD";

TEST(Utf8, ValidTextIsKept) {
  const std::string text = "walk \xC3\xA9t\xC3\xA9 \xE6\xAD\xA9\xE3\x81\x8F \xF0\x9F\x8F\x83 \t\n";
  EXPECT_EQ(invalid_utf8_offset(text), std::string::npos);
  EXPECT_EQ(printable_utf8(text), text);
}

TEST(Utf8, EveryKindOfInvalidSequenceIsReplaced) {
  const struct {
    std::string bytes, printable;
    std::size_t offset;
  } cases[] = {
      {"a\xFF", "a" + kFffd, 1},                               // a byte no sequence starts with
      {"\x80x", kFffd + "x", 0},                               // a stray continuation byte
      {"ab\xE2\x82", "ab" + kFffd + kFffd, 2},                 // truncated
      {"\xC0\xAF", kFffd + kFffd, 0},                          // overlong '/'
      {"\xED\xA0\x80", kFffd + kFffd + kFffd, 0},              // a lone surrogate (U+D800)
      {"\xF4\x90\x80\x80", kFffd + kFffd + kFffd + kFffd, 0},  // beyond U+10FFFF
  };
  for (const auto& c : cases) {
    EXPECT_EQ(invalid_utf8_offset(c.bytes), c.offset);
    EXPECT_EQ(printable_utf8(c.bytes), c.printable);
  }
}

TEST(Utf8, ControlsXmlCannotHoldAreReplacedOnRequest) {
  const std::string text = std::string("a\0b\x01\x1F\t\n\r", 8);
  EXPECT_EQ(printable_utf8(text), "a" + kFffd + "b" + kFffd + kFffd + "\t\n\r");
  EXPECT_EQ(printable_utf8(text, /*controls=*/false), text);
  // Bidi controls are valid characters: kept (they are drawn as the text says).
  EXPECT_EQ(printable_utf8("\xE2\x80\xAE"), "\xE2\x80\xAE");
}

}  // namespace
}  // namespace dyncomic
