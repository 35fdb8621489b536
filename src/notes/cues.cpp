#include "dyncomic/notes/cues.h"

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include "dyncomic/common/ascii.h"
#include "dyncomic/common/error.h"
#include "dyncomic/common/str_cat.h"

namespace dyncomic {
namespace {

constexpr std::string_view kByteOrderMark = "\xEF\xBB\xBF";
constexpr std::string_view kArrow = "-->";
// What joins the texts of several cues under one panel.
constexpr std::string_view kCueSeparator = " / ";

struct Line {
  std::string_view text;
  int number = 0;  // 1-based
};

class Reader {
 public:
  Reader(std::string_view text, std::string file) : file_(std::move(file)) {
    if (text.size() > kMaxCueFileBytes)
      fail(0, str_cat("the file is larger than ", std::to_string(kMaxCueFileBytes >> 20),
                      " MiB: no cue file is"));
    if (text.starts_with(kByteOrderMark)) text.remove_prefix(kByteOrderMark.size());
    // Lines end at LF, CRLF or a lone CR (WebVTT §4.1 allows all three).
    int number = 1;
    std::size_t at = 0;
    while (at < text.size()) {
      std::size_t end = text.find_first_of("\r\n", at);
      if (end == std::string_view::npos) end = text.size();
      lines_.push_back({text.substr(at, end - at), number++});
      if (end < text.size() && text[end] == '\r' && end + 1 < text.size() && text[end + 1] == '\n')
        ++end;
      at = end + 1;
    }
    for (const Line& line : lines_) check_text(line);
  }

  [[noreturn]] void fail(int line, const std::string& message) const {
    throw InputError({file_, line, 0}, message);
  }

  const std::vector<Line>& lines() const { return lines_; }
  const std::string& file() const { return file_; }

 private:
  // UTF-8 (RFC 3629) without control characters but tab.
  void check_text(const Line& line) const {
    const std::string_view s = line.text;
    for (std::size_t i = 0; i < s.size();) {
      const auto c = static_cast<unsigned char>(s[i]);
      if (c < 0x80) {
        if (c < 0x20 && c != '\t') fail(line.number, "a control character in the text");
        if (c == 0x7F) fail(line.number, "a control character in the text");
        ++i;
        continue;
      }
      const int length = c >= 0xC2 && c <= 0xDF   ? 2
                         : c >= 0xE0 && c <= 0xEF ? 3
                         : c >= 0xF0 && c <= 0xF4 ? 4
                                                  : 0;
      if (length == 0 || i + static_cast<std::size_t>(length) > s.size())
        fail(line.number, "text that is not UTF-8");
      char32_t code = c & (0xFF >> (length + 1));
      for (int k = 1; k < length; ++k) {
        const auto next = static_cast<unsigned char>(s[i + static_cast<std::size_t>(k)]);
        if ((next & 0xC0) != 0x80) fail(line.number, "text that is not UTF-8");
        code = (code << 6) | (next & 0x3F);
      }
      const char32_t least = length == 2 ? 0x80 : length == 3 ? 0x800 : 0x10000;
      if (code < least || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF))
        fail(line.number, "text that is not UTF-8");
      i += static_cast<std::size_t>(length);
    }
  }

  std::string file_;
  std::vector<Line> lines_;
};

bool is_digit(char c) { return c >= '0' && c <= '9'; }

bool blank(std::string_view s) { return s.find_first_not_of(" \t") == std::string_view::npos; }

std::string_view trim(std::string_view s) {
  const std::size_t first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  return s.substr(first, s.find_last_not_of(" \t") - first + 1);
}

// Digits at `at` (at least `least`, at most `most`), their value.
bool digits(std::string_view s, std::size_t& at, std::size_t least, std::size_t most, long& value) {
  std::size_t end = at;
  while (end < s.size() && end - at < most && is_digit(s[end])) ++end;
  if (end - at < least) return false;
  std::from_chars(s.data() + at, s.data() + end, value);
  at = end;
  return true;
}

// A timestamp: WebVTT "[HH:]MM:SS.mmm" (hours one or more digits), SubRip
// "HH:MM:SS,mmm" (a '.' is read too, as tools write both). Seconds, or
// nothing when `s` holds none at `at`.
std::optional<double> timestamp(std::string_view s, std::size_t& at, CueFormat format) {
  long parts[3] = {0, 0, 0};
  int count = 0;
  std::size_t p = at;
  while (true) {
    long value = 0;
    if (!digits(s, p, count == 0 ? 1 : 2, count == 0 ? 9 : 2, value)) return std::nullopt;
    if (count == 3) return std::nullopt;
    parts[count++] = value;
    if (p < s.size() && s[p] == ':') {
      ++p;
      continue;
    }
    break;
  }
  if (count < 2 || (format == CueFormat::kSubRip && count != 3)) return std::nullopt;
  if (p >= s.size() || !(s[p] == '.' || (format == CueFormat::kSubRip && s[p] == ',')))
    return std::nullopt;
  ++p;
  long millis = 0;
  if (!digits(s, p, 3, 3, millis)) return std::nullopt;
  const long hours = count == 3 ? parts[0] : 0;
  const long minutes = parts[count - 2], seconds = parts[count - 1];
  if (minutes > 59 || seconds > 59) return std::nullopt;
  at = p;
  return static_cast<double>(hours) * 3600 + static_cast<double>(minutes) * 60 +
         static_cast<double>(seconds) + static_cast<double>(millis) / 1000;
}

// "START --> END[ settings]" into the cue; fails at the line otherwise.
void read_timing(const Reader& reader, const Line& line, CueFormat format, Cue& cue) {
  const std::string_view s = line.text;
  const char* expected = format == CueFormat::kWebVtt
                             ? "expected a cue timing 'HH:MM:SS.mmm --> HH:MM:SS.mmm'"
                             : "expected a cue timing 'HH:MM:SS,mmm --> HH:MM:SS,mmm'";
  std::size_t at = s.find_first_not_of(" \t");
  if (at == std::string_view::npos) reader.fail(line.number, expected);
  const auto start = timestamp(s, at, format);
  if (!start) reader.fail(line.number, str_cat("bad start time: ", expected));
  at = s.find_first_not_of(" \t", at);
  if (at == std::string_view::npos || s.substr(at, kArrow.size()) != kArrow)
    reader.fail(line.number, expected);
  at = s.find_first_not_of(" \t", at + kArrow.size());
  if (at == std::string_view::npos) reader.fail(line.number, str_cat("no end time: ", expected));
  const auto end = timestamp(s, at, format);
  if (!end) reader.fail(line.number, str_cat("bad end time: ", expected));
  // WebVTT cue settings (position, align, ...) follow a space; nothing
  // else may follow the end time.
  if (at < s.size() && s[at] != ' ' && s[at] != '\t')
    reader.fail(line.number, str_cat("bad end time: ", expected));
  if (*end < *start) reader.fail(line.number, "the cue ends before it starts");
  cue.start = *start;
  cue.end = *end;
  cue.line = line.number;
}

// The text of a cue line as a page shows it: markup (<b>, <i>, <v Name>,
// <00:01.000>, SubRip's {\an8}) removed, the entities of WebVTT decoded.
std::string plain_text(std::string_view s) {
  std::string out;
  for (std::size_t i = 0; i < s.size();) {
    if (s[i] == '<') {
      const std::size_t close = s.find('>', i);
      if (close != std::string_view::npos) {
        i = close + 1;
        continue;
      }
    }
    if (s[i] == '{' && i + 1 < s.size() && s[i + 1] == '\\') {
      const std::size_t close = s.find('}', i);
      if (close != std::string_view::npos) {
        i = close + 1;
        continue;
      }
    }
    if (s[i] == '&') {
      static constexpr std::pair<std::string_view, std::string_view> kEntities[] = {
          {"&amp;", "&"},  {"&lt;", "<"},       {"&gt;", ">"},
          {"&nbsp;", " "}, {"&lrm;", "\u200E"}, {"&rlm;", "\u200F"}};
      bool decoded = false;
      for (const auto& [name, value] : kEntities) {
        if (s.substr(i, name.size()) == name) {
          out += value;
          i += name.size();
          decoded = true;
          break;
        }
      }
      if (decoded) continue;
    }
    out += s[i++];
  }
  return out;
}

CueTrack read_blocks(const Reader& reader, CueFormat format) {
  const std::vector<Line>& lines = reader.lines();
  std::size_t i = 0;
  const auto skip_blank = [&] {
    while (i < lines.size() && blank(lines[i].text)) ++i;
  };
  if (format == CueFormat::kWebVtt) {
    // WebVTT §4.1: "WEBVTT", then a space, tab or the line's end; a header
    // block up to the first blank line.
    const std::string_view first = lines.empty() ? std::string_view() : lines[0].text;
    if (!first.starts_with("WEBVTT") || (first.size() > 6 && first[6] != ' ' && first[6] != '\t'))
      reader.fail(1, lines.empty() || (lines.size() == 1 && blank(first))
                         ? "empty file: expected a WebVTT file (its first line 'WEBVTT')"
                         : "expected 'WEBVTT' as the first line of a WebVTT file");
    while (i < lines.size() && !blank(lines[i].text)) ++i;
  }
  CueTrack track;
  track.source = reader.file();
  std::map<std::string, int, std::less<>> ids;  // id → its line
  while (true) {
    skip_blank();
    if (i >= lines.size()) break;
    const Line& head = lines[i];
    if (format == CueFormat::kWebVtt) {
      const std::string_view t = head.text;
      const auto block = [&](std::string_view word) {
        return t.starts_with(word) &&
               (t.size() == word.size() || t[word.size()] == ' ' || t[word.size()] == '\t');
      };
      if (block("NOTE") || block("STYLE") || block("REGION")) {
        while (i < lines.size() && !blank(lines[i].text)) ++i;
        continue;
      }
    }
    Cue cue;
    if (format == CueFormat::kSubRip) {
      const std::string_view counter = trim(head.text);
      long value = 0;
      std::size_t at = 0;
      if (!digits(counter, at, 1, 9, value) || at != counter.size())
        reader.fail(head.number, str_cat("expected a cue number, found '",
                                         std::string(counter.substr(0, 40)), "'"));
      cue.id = std::string(counter);
      ++i;
    } else if (head.text.find(kArrow) == std::string_view::npos) {
      // A line that starts with a time is a timing gone wrong, not a cue id.
      const std::string_view id = trim(head.text);
      std::size_t at = 0;
      if (timestamp(id, at, format)) read_timing(reader, head, format, cue);
      cue.id = std::string(id);
      ++i;
    }
    if (!cue.id.empty()) {
      const auto [it, added] = ids.emplace(cue.id, head.number);
      if (!added)
        reader.fail(head.number,
                    str_cat("cue id '", cue.id.substr(0, 40), "' given twice (first at line ",
                            std::to_string(it->second), ")"));
    }
    if (i >= lines.size() || blank(lines[i].text))
      reader.fail(head.number, "expected a cue timing after the cue id");
    read_timing(reader, lines[i], format, cue);
    ++i;
    for (; i < lines.size() && !blank(lines[i].text); ++i) {
      // WebVTT §4.1: a cue's text holds no "-->"; one there means a blank
      // line is missing before the next cue.
      if (format == CueFormat::kWebVtt && lines[i].text.find(kArrow) != std::string_view::npos)
        reader.fail(lines[i].number, "'-->' in a cue's text: a blank line missing before a cue?");
      const std::string text = std::string(trim(plain_text(lines[i].text)));
      if (text.empty()) continue;
      if (!cue.text.empty()) cue.text += ' ';
      cue.text += text;
      if (cue.text.size() > kMaxCueTextBytes)
        reader.fail(lines[i].number, str_cat("a cue longer than ", std::to_string(kMaxCueTextBytes),
                                             " bytes of text"));
    }
    if (track.cues.size() == kMaxCues)
      reader.fail(cue.line, str_cat("more than ", std::to_string(kMaxCues), " cues"));
    track.cues.push_back(std::move(cue));
  }
  if (track.cues.empty())
    reader.fail(lines.empty() ? 1 : lines.back().number,
                lines.empty() || std::all_of(lines.begin(), lines.end(),
                                             [](const Line& l) { return blank(l.text); })
                    ? "empty file: no cues"
                    : "no cues in the file");
  return track;
}

}  // namespace

CueTrack parse_cues(std::string_view text, CueFormat format, const std::string& file_name) {
  const Reader reader(text, file_name);
  return read_blocks(reader, format);
}

CueTrack read_cue_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({path, 0, 0}, "cannot open the cue file");
  in.seekg(0, std::ios::end);
  const auto size = in.tellg();
  if (size > static_cast<std::streamoff>(kMaxCueFileBytes))
    throw InputError({path, 0, 0},
                     str_cat("the file is larger than ", std::to_string(kMaxCueFileBytes >> 20),
                             " MiB: no cue file is"));
  in.seekg(0);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (in.bad()) throw InputError({path, 0, 0}, "cannot read the cue file");
  const std::string text = bytes.str();
  const std::string extension = ascii_lower(std::filesystem::path(path).extension().string());
  std::string_view body = text;
  if (body.starts_with(kByteOrderMark)) body.remove_prefix(kByteOrderMark.size());
  const bool vtt = extension == ".vtt" || (extension != ".srt" && body.starts_with("WEBVTT"));
  return parse_cues(text, vtt ? CueFormat::kWebVtt : CueFormat::kSubRip, path);
}

std::string cue_text_between(const CueTrack& track, double start, double end) {
  std::string text;
  for (const Cue& cue : track.cues) {
    if (!(cue.start < end && cue.end > start) || cue.text.empty()) continue;
    if (!text.empty()) text += kCueSeparator;
    text += cue.text;
  }
  return text;
}

std::vector<double> cue_boundaries(const CueTrack& track) {
  std::vector<double> times;
  for (const Cue& cue : track.cues) {
    times.push_back(cue.start);
    times.push_back(cue.end);
  }
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  return times;
}

}  // namespace dyncomic
