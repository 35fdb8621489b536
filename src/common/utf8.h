// UTF-8 as text leaves the program: every string that goes into a file
// other people open (a PDF's metadata and outline, an SVG's title, JSON) is
// valid UTF-8, whatever bytes came in (file names, joint names, --title).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace dyncomic {

// The byte offset of the first invalid UTF-8 sequence in `text` (a stray
// continuation byte, a truncated or overlong sequence, an encoded surrogate,
// a code point beyond U+10FFFF), or std::string_view::npos when it is valid.
std::size_t invalid_utf8_offset(std::string_view text);

// `text` with each invalid sequence replaced by U+FFFD, the visible
// replacement character, one per invalid byte; and, where `controls` is
// true, with each C0 control but tab, line feed and carriage return (NUL
// included, which XML 1.0 cannot hold even escaped) replaced too.
std::string printable_utf8(std::string_view text, bool controls = true);

}  // namespace dyncomic
