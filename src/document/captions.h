// The texts of a comic: panel captions and the placeholders of headers and
// footers (docs/layout-format.md, "Placeholders").
#pragma once

#include <string>

#include "dyncomic/common/frame_range.h"
#include "dyncomic/motion/poses.h"

namespace dyncomic {

// A motion's name for captions and titles: its file name without folder and
// extension ("131_03" for ".../131_03.bvh"); "motion" for standard input.
std::string motion_name(const Poses& poses);

// The motion's file name without its folder ("131_03.bvh"); "stdin" for
// standard input. What {file} shows.
std::string motion_file_name(const Poses& poses);

// `format` with the placeholders of one panel replaced: {frames} "frames A–B",
// {first}, {last} (frames as numbered in the file), {time} "S–E s" (or
// "m:ss.ss–m:ss.ss" once the end is a minute or more), {start}, {end}
// (seconds from the file's start, the end being that of the panel's last
// frame), {duration}, {panel} (1-based), {motion}.
std::string caption_text(const std::string& format, const Poses& poses, FrameRange frames,
                         int panel_number);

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
