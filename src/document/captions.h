// The texts of a comic: panel captions and the placeholders of headers and
// footers (docs/layout-format.md, "Placeholders").
#pragma once

#include <string>

#include "dyncomic/common/frame_range.h"
#include "dyncomic/document/timecode.h"
#include "dyncomic/motion/poses.h"

namespace dyncomic {

// A motion's name for captions and titles: its file name without folder and
// extension ("131_03" for ".../131_03.bvh"); "motion" for standard input.
std::string motion_name(const Poses& poses);

// The motion's file name without its folder ("131_03.bvh"); "stdin" for
// standard input. What {file} shows.
std::string motion_file_name(const Poses& poses);

// What a caption shows beyond its frames: the timecode's clock (none: the
// motion's rate rounded to a standard one, from 00:00:00:00) and the note
// (the text of the notes overlapping the panel; "" when none).
struct CaptionExtras {
  const TimecodeClock* timecode = nullptr;
  std::string note;
};

// `format` with the placeholders of one panel replaced: {frames} "frames A–B",
// {first}, {last} (frames as numbered in the file), {time} "S–E s" (or
// "m:ss.ss–m:ss.ss" once the end is a minute or more), {start}, {end}
// (seconds from the file's start, the end being that of the panel's last
// frame), {duration}, {panel} (1-based), {motion}, {timecode} (the SMPTE
// label of the panel's first frame), {timecode-out} (of the instant its last
// frame ends), {note}. A line that holds only {note} and no note is left out.
std::string caption_text(const std::string& format, const Poses& poses, FrameRange frames,
                         int panel_number, const CaptionExtras& extras = {});

// The clock {timecode} uses by default for `poses`: its rate rounded to the
// nearest standard timecode rate, starting at 00:00:00:00.
TimecodeClock default_timecode_clock(const Poses& poses);

// What a header or footer shows on one page.
struct PageText {
  std::string title, motion, file;
  int page = 0, pages = 0;  // 1-based page number, page count
};

// `format` with {title}, {motion}, {file}, {page} and {pages} replaced.
std::string page_band_text(const std::string& format, const PageText& values);

// The seconds `seconds` as captions write them: "12.50" below a minute,
// "1:02.50" from one on, with `decimals` decimals.
std::string format_seconds(double seconds, int decimals = 2);

}  // namespace dyncomic
