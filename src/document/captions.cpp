#include "dyncomic/document/captions.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string_view>

#include "dyncomic/common/str_cat.h"

namespace dyncomic {
namespace {

constexpr std::string_view kEnDash = "\xE2\x80\x93";

std::string replace_all(std::string text, std::string_view key, std::string_view value) {
  for (std::size_t at = text.find(key); at != std::string::npos;
       at = text.find(key, at + value.size()))
    text.replace(at, key.size(), value);
  return text;
}

bool from_standard_input(const Poses& poses) { return poses.source.empty() || poses.source == "-"; }

}  // namespace

std::string format_seconds(double seconds, int decimals) {
  char text[48];
  if (seconds < 60) {
    std::snprintf(text, sizeof text, "%.*f", decimals, seconds);
  } else {
    const double rounded =
        std::round(seconds * std::pow(10.0, decimals)) / std::pow(10.0, decimals);
    const int minutes = static_cast<int>(rounded / 60);
    const double rest = rounded - 60.0 * minutes;
    std::snprintf(text, sizeof text, "%d:%0*.*f", minutes, decimals + 3, decimals, rest);
  }
  return text;
}

std::string motion_name(const Poses& poses) {
  if (from_standard_input(poses)) return "motion";
  return std::filesystem::path(poses.source).stem().string();
}

std::string motion_file_name(const Poses& poses) {
  if (from_standard_input(poses)) return "stdin";
  return std::filesystem::path(poses.source).filename().string();
}

TimecodeClock default_timecode_clock(const Poses& poses) {
  return {nearest_timecode_rate(poses.frame_time > 0 ? 1 / poses.frame_time : 24), 0};
}

std::string caption_text(const std::string& format, const Poses& poses, FrameRange frames,
                         int panel_number, const CaptionExtras& extras) {
  const int first = poses.first_source_frame + frames.first;
  const int last = poses.first_source_frame + frames.last;
  // A panel covers its frames' time: from its first frame to the end of its
  // last, so consecutive panels' times meet (0.00–1.00, 1.00–2.00).
  const double start = first * poses.frame_time;
  const double end = (last + 1) * poses.frame_time;
  const std::string start_text = format_seconds(start), end_text = format_seconds(end);
  std::string text = replace_all(
      format, "{frames}", str_cat("frames ", std::to_string(first), kEnDash, std::to_string(last)));
  text = replace_all(text, "{first}", std::to_string(first));
  text = replace_all(text, "{last}", std::to_string(last));
  // "1.00–2.00 s", or "1:02.50–1:04.00" once minutes show (no unit needed).
  text = replace_all(text, "{time}", str_cat(start_text, kEnDash, end_text, end < 60 ? " s" : ""));
  text = replace_all(text, "{start}", start_text);
  text = replace_all(text, "{end}", end_text);
  text = replace_all(text, "{duration}",
                     str_cat(format_seconds(end - start), end - start < 60 ? " s" : ""));
  text = replace_all(text, "{panel}", std::to_string(panel_number));
  text = replace_all(text, "{motion}", motion_name(poses));
  if (text.find("{timecode") != std::string::npos) {
    const TimecodeClock clock =
        extras.timecode != nullptr ? *extras.timecode : default_timecode_clock(poses);
    text = replace_all(text, "{timecode}", timecode_at(start, clock));
    text = replace_all(text, "{timecode-out}", timecode_at(end, clock));
  }
  // A line of nothing but {note} goes when there is no note, so panels
  // without one keep their frames and times at the band's full size.
  if (extras.note.empty()) {
    text = replace_all(text, "\n{note}", "");
    text = replace_all(text, "{note}\n", "");
  }
  return replace_all(text, "{note}", extras.note);
}

std::string page_band_text(const std::string& format, const PageText& values) {
  std::string result = replace_all(format, "{title}", values.title);
  result = replace_all(result, "{motion}", values.motion);
  result = replace_all(result, "{file}", values.file);
  result = replace_all(result, "{page}", std::to_string(values.page));
  return replace_all(result, "{pages}", std::to_string(values.pages));
}

}  // namespace dyncomic
