// The malformed cue-file corpus: each case is a small WebVTT or SubRip file
// wrong in one way, with the one-line error it must produce (line, message),
// or, for what the formats allow (a byte order mark, CRLF line ends, a very
// long cue), the cues it must read. Used by the reader test (library) and by
// the CLI test (exit code, stderr).
#pragma once

#include <string>
#include <vector>

namespace dyncomic::testing {

// Three cues; the second spans two seconds. Lines:
//  1 WEBVTT             5 intro               9 00:00:01.500 --> 00:00:03.500
//  2 (blank)            6 00:00:00.000 --> .. 10 Turn &amp; look
//  3 NOTE a comment     7 Walk in.            11 (blank)
//  4 (blank)            8 (blank)             12 00:00:03.500 --> 00:00:04.000 / 13 Stop.
inline const std::string kValidVtt =
    "WEBVTT\n"
    "\n"
    "NOTE a comment\n"
    "\n"
    "intro\n"
    "00:00:00.000 --> 00:00:01.000 align:start\n"
    "<v Director>Walk in.\n"
    "\n"
    "00:00:01.500 --> 00:00:03.500\n"
    "Turn &amp; look\n"
    "\n"
    "00:03.500 --> 00:04.000\n"
    "Stop.\n";

// The same cues as SubRip.
inline const std::string kValidSrt =
    "1\n"
    "00:00:00,000 --> 00:00:01,000\n"
    "<i>Walk in.</i>\n"
    "\n"
    "2\n"
    "00:00:01,500 --> 00:00:03,500\n"
    "Turn & look\n"
    "\n"
    "3\n"
    "00:00:03,500 --> 00:00:04,000\n"
    "Stop.\n";

struct MalformedCueCase {
  const char* name;
  bool vtt;  // WebVTT, else SubRip
  std::string text;
  int line;             // 0: the file is read (the cues below)
  std::string message;  // the message after "file:line: "; for a read file, its cue texts
};

inline std::vector<MalformedCueCase> malformed_cue_cases() {
  const std::string long_cue(5000, 'a');
  return {
      {"empty WebVTT", true, "", 1, "empty file: expected a WebVTT file (its first line 'WEBVTT')"},
      {"empty SubRip", false, "", 1, "empty file: no cues"},
      {"blank SubRip", false, "\n\n  \n", 3, "empty file: no cues"},
      {"no header", true, "00:00:00.000 --> 00:00:01.000\nHi\n", 1,
       "expected 'WEBVTT' as the first line of a WebVTT file"},
      {"header glued", true, "WEBVTTX\n\n00:00.000 --> 00:01.000\nHi\n", 1,
       "expected 'WEBVTT' as the first line of a WebVTT file"},
      {"header only", true, "WEBVTT\n\n", 2, "no cues in the file"},
      {"bad start", true, "WEBVTT\n\n00:00:0.000 --> 00:00:01.000\nHi\n", 3,
       "bad start time: expected a cue timing 'HH:MM:SS.mmm --> HH:MM:SS.mmm'"},
      {"bad end", true, "WEBVTT\n\n00:00:00.000 --> 00:00:01.00\nHi\n", 3,
       "bad end time: expected a cue timing 'HH:MM:SS.mmm --> HH:MM:SS.mmm'"},
      {"seconds 60", true, "WEBVTT\n\n00:00:60.000 --> 00:01:01.000\nHi\n", 3,
       "bad start time: expected a cue timing 'HH:MM:SS.mmm --> HH:MM:SS.mmm'"},
      {"no arrow", true, "WEBVTT\n\n00:00:00.000 00:00:01.000\nHi\n", 3,
       "expected a cue timing 'HH:MM:SS.mmm --> HH:MM:SS.mmm'"},
      {"ends before it starts", true, "WEBVTT\n\n00:00:02.000 --> 00:00:01.000\nHi\n", 3,
       "the cue ends before it starts"},
      {"id without timing", true, "WEBVTT\n\nfirst\n\n00:00.000 --> 00:01.000\nHi\n", 3,
       "expected a cue timing after the cue id"},
      {"duplicate id", true,
       "WEBVTT\n\nshot\n00:00.000 --> 00:01.000\nA\n\nshot\n00:01.000 --> 00:02.000\nB\n", 7,
       "cue id 'shot' given twice (first at line 3)"},
      {"missing blank line", true,
       "WEBVTT\n\n00:00.000 --> 00:01.000\nA\n00:01.000 --> 00:02.000\nB\n", 5,
       "'-->' in a cue's text: a blank line missing before a cue?"},
      {"SubRip comma in WebVTT", true, "WEBVTT\n\n00:00:00,000 --> 00:00:01,000\nHi\n", 3,
       "bad start time: expected a cue timing 'HH:MM:SS.mmm --> HH:MM:SS.mmm'"},
      {"SubRip counter missing", false, "00:00:00,000 --> 00:00:01,000\nHi\n", 1,
       "expected a cue number, found '00:00:00,000 --> 00:00:01,000'"},
      {"SubRip duplicate counter", false,
       "1\n00:00:00,000 --> 00:00:01,000\nA\n\n1\n00:00:01,000 --> 00:00:02,000\nB\n", 5,
       "cue id '1' given twice (first at line 1)"},
      {"SubRip without hours", false, "1\n00:00,000 --> 00:01,000\nA\n", 2,
       "bad start time: expected a cue timing 'HH:MM:SS,mmm --> HH:MM:SS,mmm'"},
      {"not UTF-8", true, "WEBVTT\n\n00:00.000 --> 00:01.000\nCaf\xE9\n", 4,
       "text that is not UTF-8"},
      {"NUL byte", false, std::string("1\n00:00:00,000 --> 00:00:01,000\nA") + '\0' + "B\n", 3,
       "a control character in the text"},
      {"too long", true, "WEBVTT\n\n00:00.000 --> 00:01.000\n" + std::string(17000, 'b') + "\n", 4,
       "a cue longer than 16384 bytes of text"},
      // What the formats allow, read.
      {"byte order mark", true, "\xEF\xBB\xBFWEBVTT\n\n00:00.000 --> 00:01.000\nHi\n", 0, "Hi"},
      {"byte order mark SubRip", false,
       "\xEF\xBB\xBF"
       "1\r\n00:00:00,000 --> 00:00:01,000\r\nHi\r\n",
       0, "Hi"},
      {"CRLF", true, "WEBVTT\r\n\r\n00:00.000 --> 00:01.000\r\nOne\r\ntwo\r\n\r\n", 0, "One two"},
      {"lone CR", true, "WEBVTT\r\r00:00.000 --> 00:01.000\rHi\r", 0, "Hi"},
      {"cue of 5000 characters", true, "WEBVTT\n\n00:00.000 --> 00:01.000\n" + long_cue + "\n", 0,
       long_cue},
      {"overlapping cues", true,
       "WEBVTT\n\n00:00.000 --> 00:02.000\nA\n\n00:01.000 --> 00:03.000\nB\n", 0, "A|B"},
  };
}

}  // namespace dyncomic::testing
