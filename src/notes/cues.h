// Notes from a caption track: WebVTT (W3C WebVTT, .vtt) and SubRip (.srt)
// cue files, the subtitle formats video and editing tools write, read into
// timed texts that a comic shows under the panels they overlap.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace dyncomic {

// One cue: a text shown from `start` to `end`, seconds from the motion's start.
struct Cue {
  std::string id;  // WebVTT cue identifier or SubRip counter; "" when none
  double start = 0, end = 0;
  std::string text;  // its lines joined by spaces, markup removed, entities decoded
  int line = 0;      // the line of its timing, for messages
};

struct CueTrack {
  std::string source;     // the file, for messages
  std::vector<Cue> cues;  // in file order
};

enum class CueFormat { kWebVtt, kSubRip };

// Limits that keep a cue file's cost bounded: a file of at most
// kMaxCueFileBytes (a feature film's subtitles are under 200 KB), cues of at
// most kMaxCueTextBytes of text each (far beyond what a caption band shows;
// the rest would only be cut) and at most kMaxCues cues.
inline constexpr std::size_t kMaxCueFileBytes = 16u << 20;
inline constexpr std::size_t kMaxCueTextBytes = 16u << 10;
inline constexpr std::size_t kMaxCues = 100000;

// Parses a cue file of `format`. A UTF-8 byte order mark and CRLF line ends
// are read as the formats allow. Throws InputError at `file_name`:LINE for
// an empty file or one without cues, a missing WEBVTT header, a bad
// timestamp, a cue that ends before it starts, a cue id given twice, a
// SubRip counter that is no number, text that is no UTF-8, and what exceeds
// the limits above.
CueTrack parse_cues(std::string_view text, CueFormat format, const std::string& file_name);

// Reads the cue file at `path`: WebVTT for .vtt or text that starts with
// "WEBVTT", SubRip otherwise. Throws InputError as parse_cues does, or
// naming the path when it cannot be read.
CueTrack read_cue_file(const std::string& path);

// The texts of the cues that overlap [start, end) seconds (a cue touching
// it only at an end does not), in file order, joined by " / ".
std::string cue_text_between(const CueTrack& track, double start, double end);

// The instants where cues start or end, seconds, sorted, each once.
std::vector<double> cue_boundaries(const CueTrack& track);

}  // namespace dyncomic
