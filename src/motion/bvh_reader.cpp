// BVH reader.
//
// The format as found in the wild (DESIGN §3.1): any channel order, 0–6
// channels on any joint, several ROOTs, `End Site` in any letter case, braces
// on the joint's own line or not, joint names with spaces, tabs, CRLF or lone
// CR line ends, blank lines, a UTF-8 BOM, `Frames:` followed by tabs, numbers
// such as `.0083333` or `1.2E-16`.
//
// The hierarchy is small and read token by token; the motion section is most
// of the file and is read line by line with fast_float. Nothing recurses
// (nesting depth is bounded only by the file), nothing is allocated from a
// declared count before the data backs it.
#include "dyncomic/motion/bvh_reader.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cerrno>
#include <cmath>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <limits>
#include <optional>
#include <span>
#include <sys/mman.h>
#include <sys/stat.h>
#include <thread>
#include <unistd.h>

#include <fast_float/fast_float.h>

#include "dyncomic/common/error.h"

namespace dyncomic {
namespace {

// No real capture has an angle (degrees) or coordinate beyond this; larger
// values are corruption, and accepting them would only move the failure into
// the trigonometry or the drawing.
constexpr double kMaxAbsValue = 1e9;
// Frame times are at most this long (1 fps is already a slide show).
constexpr double kMaxFrameTime = 60.0;
// Quoted text in messages is cut to this many characters.
constexpr std::size_t kMaxQuote = 40;

std::string quote(std::string_view text) {
  std::string shown(text.substr(0, kMaxQuote));
  if (text.size() > kMaxQuote) shown += "...";
  for (char& c : shown)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
  return "'" + shown + "'";
}

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\f' || c == '\v'; }
bool is_line_end(char c) { return c == '\n' || c == '\r'; }

bool iequals(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) ==
                  std::tolower(static_cast<unsigned char>(y));
         });
}

std::optional<Channel> parse_channel(std::string_view name) {
  static constexpr std::array<std::pair<std::string_view, Channel>, 6> kNames{{
      {"Xposition", Channel::kXposition},
      {"Yposition", Channel::kYposition},
      {"Zposition", Channel::kZposition},
      {"Xrotation", Channel::kXrotation},
      {"Yrotation", Channel::kYrotation},
      {"Zrotation", Channel::kZrotation},
  }};
  for (const auto& [text, channel] : kNames)
    if (iequals(name, text)) return channel;
  return std::nullopt;
}

// A cursor over the text that knows its line and column. Lines end at LF,
// CRLF or a lone CR.
class Cursor {
 public:
  Cursor(std::string_view text, const std::string& file) : text_(text), file_(file) {
    // A UTF-8 byte order mark is not part of the first keyword.
    if (text_.substr(0, 3) == "\xEF\xBB\xBF") pos_ = 3;
    line_start_ = pos_;
  }

  bool at_end() const { return pos_ >= text_.size(); }
  std::size_t pos() const { return pos_; }
  int line() const { return line_; }
  std::string_view text() const { return text_; }
  const std::string& file() const { return file_; }

  SourceLocation here() const { return where(pos_); }
  // Location of `offset`, which must lie on the current line.
  SourceLocation where(std::size_t offset) const {
    return {file_, line_, static_cast<int>(offset - line_start_) + 1};
  }
  SourceLocation line_only() const { return {file_, line_, 0}; }

  [[noreturn]] void fail(std::size_t offset, const std::string& message) const {
    throw InputError(where(offset), message);
  }

  // Skips spaces and tabs on the current line.
  void skip_spaces() {
    while (pos_ < text_.size() && is_space(text_[pos_])) ++pos_;
  }
  // Skips white space including line ends.
  void skip_white() {
    for (;;) {
      skip_spaces();
      if (pos_ < text_.size() && is_line_end(text_[pos_]))
        next_line();
      else
        return;
    }
  }
  // Moves past the line end at pos_ (if any).
  void next_line() {
    if (pos_ < text_.size() && text_[pos_] == '\r') {
      ++pos_;
      if (pos_ < text_.size() && text_[pos_] == '\n') ++pos_;
    } else if (pos_ < text_.size() && text_[pos_] == '\n') {
      ++pos_;
    }
    ++line_;
    line_start_ = pos_;
  }
  // The next white-space-delimited word on any line (empty at the end).
  std::string_view word() {
    skip_white();
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !is_space(text_[pos_]) && !is_line_end(text_[pos_])) ++pos_;
    return text_.substr(start, pos_ - start);
  }
  // Looks at the next word without consuming it.
  std::string_view peek_word() {
    Cursor copy = *this;
    return copy.word();
  }
  // The rest of the current line, trimmed.
  std::string_view rest_of_line() {
    skip_spaces();
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !is_line_end(text_[pos_])) ++pos_;
    std::size_t end = pos_;
    while (end > start && is_space(text_[end - 1])) --end;
    return text_.substr(start, end - start);
  }
  // Puts the cursor back to `offset` on the current line.
  void rewind_to(std::size_t offset) { pos_ = offset; }
  std::size_t line_start() const { return line_start_; }

 private:
  std::string_view text_;
  const std::string& file_;
  std::size_t pos_ = 0;
  std::size_t line_start_ = 0;
  int line_ = 1;
};

// Parses one number token in [first, last); nullopt unless the whole token is
// a finite number. A leading '+' is accepted, as strtod does.
std::optional<double> parse_number(const char* first, const char* last) {
  if (first < last && *first == '+') ++first;
  double value = 0;
  const auto result = fast_float::from_chars(first, last, value);
  if (result.ec != std::errc() || result.ptr != last) return std::nullopt;
  return value;
}

class HierarchyReader {
 public:
  explicit HierarchyReader(Cursor& cursor) : in_(cursor) {}

  Skeleton read() {
    const std::size_t start = (in_.skip_white(), in_.pos());
    const std::string_view first = in_.word();
    if (first.empty()) in_.fail(start, "empty file: expected 'HIERARCHY'");
    if (!iequals(first, "HIERARCHY"))
      in_.fail(start, "expected 'HIERARCHY' at the start of a BVH file, found " + quote(first));

    for (;;) {
      in_.skip_white();
      const std::size_t at = in_.pos();
      const std::string_view keyword = in_.word();
      if (iequals(keyword, "ROOT")) {
        read_joint_tree();
      } else if (iequals(keyword, "MOTION")) {
        if (skeleton_.joints.empty()) in_.fail(at, "expected 'ROOT' before 'MOTION'");
        return std::move(skeleton_);
      } else if (keyword.empty()) {
        if (skeleton_.joints.empty())
          throw InputError(in_.line_only(), "unexpected end of file: expected 'ROOT'");
        throw InputError(in_.line_only(),
                         "unexpected end of file: expected 'MOTION' after the hierarchy");
      } else {
        in_.fail(at, "expected 'ROOT' or 'MOTION', found " + quote(keyword));
      }
    }
  }

 private:
  // Reads the joint block that starts at the ROOT keyword just consumed, and
  // every block nested in it, without recursion.
  void read_joint_tree() {
    std::vector<int> open;  // indices of joints whose '}' is still to come
    open_joint("ROOT", /*is_end_site=*/false, open);
    while (!open.empty()) {
      in_.skip_white();
      const std::size_t at = in_.pos();
      const std::string_view keyword = in_.word();
      Joint& joint = skeleton_.joints[static_cast<std::size_t>(open.back())];
      if (keyword == "}") {
        if (!seen_offset(open.back()))
          in_.fail(at, "joint " + quote(joint.name) + " has no OFFSET");
        open.pop_back();
      } else if (iequals(keyword, "OFFSET")) {
        if (seen_offset(open.back())) in_.fail(at, "second OFFSET in joint " + quote(joint.name));
        offsets_seen_[static_cast<std::size_t>(open.back())] = 1;
        for (int axis = 0; axis < 3; ++axis) joint.offset[axis] = read_value("OFFSET");
      } else if (iequals(keyword, "CHANNELS")) {
        if (joint.is_end_site) in_.fail(at, "an End Site has no CHANNELS");
        if (channels_seen_[static_cast<std::size_t>(open.back())])
          in_.fail(at, "second CHANNELS in joint " + quote(joint.name));
        channels_seen_[static_cast<std::size_t>(open.back())] = 1;
        read_channels(joint);
      } else if (iequals(keyword, "JOINT")) {
        if (joint.is_end_site) in_.fail(at, "an End Site cannot hold a JOINT");
        open_joint("JOINT", false, open);
      } else if (iequals(keyword, "End")) {
        const std::size_t site_at = (in_.skip_spaces(), in_.pos());
        const std::string_view site = in_.word();
        if (!iequals(site, "Site")) in_.fail(site_at, "expected 'Site' after 'End'");
        if (joint.is_end_site) in_.fail(at, "an End Site cannot hold another End Site");
        open_joint("End Site", true, open);
      } else if (iequals(keyword, "EndSite")) {
        if (joint.is_end_site) in_.fail(at, "an End Site cannot hold another End Site");
        open_joint("End Site", true, open);
      } else if (keyword.empty()) {
        throw InputError(in_.line_only(), "unexpected end of file: joint " + quote(joint.name) +
                                              " is not closed with '}'");
      } else if (iequals(keyword, "ROOT")) {
        in_.fail(at, "ROOT inside joint " + quote(joint.name) + " (missing '}'?)");
      } else if (iequals(keyword, "MOTION")) {
        in_.fail(at, "'MOTION' before joint " + quote(joint.name) + " is closed with '}'");
      } else {
        in_.fail(at, "expected OFFSET, CHANNELS, JOINT, End Site or '}' in joint " +
                         quote(joint.name) + ", found " + quote(keyword));
      }
    }
  }

  // Adds a joint for the keyword just read (ROOT/JOINT: the rest of the line
  // is its name, which may hold spaces; End Site: named "End Site") and
  // consumes its '{', which may stand on the same line or a later one.
  void open_joint(std::string_view keyword, bool is_end_site, std::vector<int>& open) {
    Joint joint;
    joint.is_end_site = is_end_site;
    joint.line = in_.line();
    joint.parent = open.empty() ? -1 : open.back();
    const std::size_t name_at = (in_.skip_spaces(), in_.pos());
    std::string_view rest = in_.rest_of_line();
    // A '{' may close the line ("JOINT Left Hip {"), and more may follow it
    // ("{ OFFSET 0 0 0"); the name is what comes before the brace.
    bool brace = false;
    if (const auto brace_at = rest.find('{'); brace_at != std::string_view::npos) {
      brace = true;
      in_.rewind_to(name_at + brace_at + 1);
      rest = rest.substr(0, brace_at);
      while (!rest.empty() && is_space(rest.back())) rest.remove_suffix(1);
    }
    if (is_end_site) {
      joint.name = "End Site";
    } else {
      if (rest.empty()) in_.fail(name_at, "expected a joint name after " + quote(keyword));
      joint.name = std::string(rest);
    }
    if (!brace) {
      in_.skip_white();
      const std::size_t at = in_.pos();
      const std::string_view token = in_.word();
      if (token.empty())
        throw InputError(in_.line_only(),
                         "unexpected end of file: expected '{' after joint " + quote(joint.name));
      if (token.front() != '{')
        in_.fail(at, "expected '{' after joint " + quote(joint.name) + ", found " + quote(token));
      in_.rewind_to(at + 1);
    }
    joint.first_channel = skeleton_.channel_count;
    skeleton_.joints.push_back(std::move(joint));
    offsets_seen_.push_back(0);
    channels_seen_.push_back(0);
    open.push_back(skeleton_.joint_count() - 1);
  }

  bool seen_offset(int joint) const { return offsets_seen_[static_cast<std::size_t>(joint)] != 0; }

  double read_value(std::string_view what) {
    in_.skip_white();
    const std::size_t at = in_.pos();
    const std::string_view token = in_.word();
    if (token.empty())
      throw InputError(in_.line_only(),
                       "unexpected end of file: expected a number in " + std::string(what));
    const auto value = parse_number(token.data(), token.data() + token.size());
    if (!value)
      in_.fail(at, "expected a number in " + std::string(what) + ", found " + quote(token));
    if (!std::isfinite(*value) || std::abs(*value) > kMaxAbsValue)
      in_.fail(at, "value out of range in " + std::string(what) + ": " + quote(token));
    return *value;
  }

  void read_channels(Joint& joint) {
    in_.skip_white();
    const std::size_t at = in_.pos();
    const std::string_view count_text = in_.word();
    int count = -1;
    if (const auto value = parse_number(count_text.data(), count_text.data() + count_text.size());
        value && *value == std::floor(*value) && *value >= 0 && *value <= 6)
      count = static_cast<int>(*value);
    if (count < 0)
      in_.fail(at,
               "expected a channel count from 0 to 6 after CHANNELS, found " + quote(count_text));
    for (int i = 0; i < count; ++i) {
      in_.skip_white();
      const std::size_t name_at = in_.pos();
      const std::string_view name = in_.word();
      const auto channel = parse_channel(name);
      if (!channel) {
        in_.fail(name_at, "CHANNELS " + std::to_string(count) + " lists " + std::to_string(i) +
                              " channel name" + (i == 1 ? "" : "s") + ", then " + quote(name) +
                              " (expected Xposition, Yposition, Zposition, Xrotation, "
                              "Yrotation or Zrotation)");
      }
      if (std::find(joint.channels.begin(), joint.channels.end(), *channel) != joint.channels.end())
        in_.fail(name_at, "channel " + quote(name) + " listed twice");
      joint.channels.push_back(*channel);
    }
    joint.first_channel = skeleton_.channel_count;
    skeleton_.channel_count += count;
  }

  Cursor& in_;
  Skeleton skeleton_;
  std::vector<char> offsets_seen_, channels_seen_;
};

// Reads "Frames: N" and "Frame Time: T", the colon attached or not.
struct MotionHeader {
  long long frames = 0;
  double frame_time = 0;
  int frames_line = 0;
};

void expect_colon(Cursor& in, std::string_view& after_keyword) {
  if (!after_keyword.empty() && after_keyword.back() == ':') return;
  in.skip_spaces();
  if (!in.at_end() && in.text()[in.pos()] == ':') in.rewind_to(in.pos() + 1);
}

MotionHeader read_motion_header(Cursor& in) {
  MotionHeader header;
  in.skip_white();
  std::size_t at = in.pos();
  std::string_view word = in.word();
  if (word.empty()) throw InputError(in.line_only(), "unexpected end of file: expected 'Frames:'");
  if (!(iequals(word, "Frames:") || iequals(word, "Frames")))
    in.fail(at, "expected 'Frames:' after MOTION, found " + quote(word));
  expect_colon(in, word);
  header.frames_line = in.line();
  in.skip_spaces();
  at = in.pos();
  const std::string_view count = in.word();
  const auto frames = parse_number(count.data(), count.data() + count.size());
  if (!frames || *frames != std::floor(*frames) || *frames < 0)
    in.fail(at, "expected a frame count after 'Frames:', found " + quote(count));
  if (*frames > std::numeric_limits<int>::max())
    in.fail(at, "frame count " + quote(count) + " is out of range");
  header.frames = static_cast<long long>(*frames);

  in.skip_white();
  at = in.pos();
  word = in.word();
  if (word.empty())
    throw InputError(in.line_only(), "unexpected end of file: expected 'Frame Time:'");
  if (!iequals(word, "Frame")) in.fail(at, "expected 'Frame Time:', found " + quote(word));
  in.skip_spaces();
  const std::size_t time_at = in.pos();
  word = in.word();
  if (!(iequals(word, "Time:") || iequals(word, "Time")))
    in.fail(time_at, "expected 'Frame Time:', found " + quote("Frame " + std::string(word)));
  expect_colon(in, word);
  in.skip_spaces();
  at = in.pos();
  const std::string_view time = in.word();
  const auto frame_time = parse_number(time.data(), time.data() + time.size());
  if (!frame_time) in.fail(at, "expected a number after 'Frame Time:', found " + quote(time));
  if (!std::isfinite(*frame_time) || *frame_time <= 0)
    in.fail(at, "frame time must be positive, found " + quote(time));
  if (*frame_time > kMaxFrameTime)
    in.fail(at, "frame time " + quote(time) + " is out of range (at most 60 seconds)");
  header.frame_time = *frame_time;
  // Whatever else is on this line is not a frame.
  in.skip_spaces();
  if (const std::size_t extra = in.pos(); !in.at_end() && !is_line_end(in.text()[extra]))
    in.fail(extra, "unexpected " + quote(in.rest_of_line()) + " after the frame time");
  return header;
}

// Frame lines are parsed in chunks of at least this many bytes, one thread
// each: the motion section is nearly the whole file, and number parsing is
// nearly all of reading it.
constexpr std::size_t kMinChunkBytes = std::size_t{1} << 20;
constexpr unsigned kMaxParseThreads = 8;

// What went wrong first in a chunk of frame lines.
struct ChunkError {
  enum class Kind { kNotANumber, kOutOfRange, kTooManyValues, kTooFewValues };
  Kind kind;
  std::size_t offset;       // of the token (or of the line, for kTooFewValues)
  std::size_t line_offset;  // of the line's start
  std::size_t values = 0;   // kTooFewValues: how many the line had
};

struct ChunkResult {
  std::size_t value_count = 0;           // values written
  std::vector<std::size_t> frame_lines;  // offset of each frame line's start
  std::optional<ChunkError> error;
};

// White-space-separated tokens in [begin, end): the most values the chunk
// can hold, so that every chunk can parse straight into its slice of the
// motion's values.
std::size_t count_tokens(std::string_view text, std::size_t begin, std::size_t end) {
  std::size_t tokens = 0;
  bool in_token = false;
  for (std::size_t p = begin; p < end; ++p) {
    const char c = text[p];
    const bool separator =
        c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
    tokens += !separator && !in_token;
    in_token = !separator;
  }
  return tokens;
}

// The position after the first line end at or after `p` (LF, CRLF or a lone CR).
std::size_t next_line_start(std::string_view text, std::size_t p) {
  while (p < text.size() && !is_line_end(text[p])) ++p;
  if (p < text.size() && text[p] == '\r') ++p;
  if (p < text.size() && text[p] == '\n') ++p;
  return p;
}

// Parses the frame lines in [begin, end): each non-blank line must hold
// exactly `width` finite numbers. Stops at the first error.
ChunkResult parse_frame_lines(std::string_view text, std::size_t begin, std::size_t end,
                              std::size_t width, double* out) {
  ChunkResult result;
  const char* const base = text.data();
  std::size_t p = begin;
  while (p < end) {
    const std::size_t line_start = p;
    std::size_t values = 0;
    for (;;) {
      while (p < end && is_space(text[p])) ++p;
      if (p >= end || is_line_end(text[p])) break;
      const std::size_t token = p;
      const char* first = base + p;
      if (*first == '+') ++first;  // as strtod accepts it
      double value = 0;
      const auto parsed = fast_float::from_chars(first, base + end, value);
      const auto stop = static_cast<std::size_t>(parsed.ptr - base);
      if (parsed.ec != std::errc() ||
          (stop < end && !is_space(text[stop]) && !is_line_end(text[stop]))) {
        result.error = ChunkError{ChunkError::Kind::kNotANumber, token, line_start};
        return result;
      }
      if (!std::isfinite(value) || std::abs(value) > kMaxAbsValue) {
        result.error = ChunkError{ChunkError::Kind::kOutOfRange, token, line_start};
        return result;
      }
      if (values == width) {
        result.error = ChunkError{ChunkError::Kind::kTooManyValues, token, line_start};
        return result;
      }
      out[result.value_count++] = value;
      ++values;
      p = stop;
    }
    if (values > 0) {
      if (values < width) {
        result.error = ChunkError{ChunkError::Kind::kTooFewValues, line_start, line_start, values};
        return result;
      }
      result.frame_lines.push_back(line_start);
    }
    p = next_line_start(text, p);
  }
  return result;
}

// The 1-based line of `offset`, counting from `from` which is on line `line`.
int line_of(std::string_view text, std::size_t from, int line, std::size_t offset) {
  for (std::size_t p = from; p < offset;) {
    const std::size_t next = next_line_start(text, p);
    if (next > offset) break;
    p = next;
    ++line;
  }
  return line;
}

// Reads the frame lines: each non-blank line holds exactly one number per channel.
void read_frames(Cursor& in, const MotionHeader& header, Motion& motion,
                 std::vector<std::string>* warnings) {
  const auto width = static_cast<std::size_t>(motion.skeleton.channel_count);
  const std::string_view text = in.text();
  in.next_line();  // frames start on the line after the frame time
  const std::size_t data_start = in.pos();
  const int data_line = in.line();

  // Split at line starts, parse the chunks side by side.
  const std::size_t bytes = text.size() - data_start;
  const unsigned hardware = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t chunks =
      std::clamp<std::size_t>(bytes / kMinChunkBytes, 1, std::min(hardware, kMaxParseThreads));
  std::vector<std::size_t> bounds{data_start};
  for (std::size_t c = 1; c < chunks; ++c)
    bounds.push_back(
        std::max(bounds.back(), next_line_start(text, data_start + bytes * c / chunks)));
  bounds.push_back(text.size());
  // Two passes over the chunks: count the tokens, then parse each chunk
  // into its own slice of the values (no copies, nothing over-allocated).
  std::vector<std::size_t> first_value(chunks + 1, 0);
  auto in_parallel = [chunks](const auto& work) {
    std::vector<std::jthread> workers;
    for (std::size_t c = 1; c < chunks; ++c) workers.emplace_back(work, c);
    work(std::size_t{0});
  };
  in_parallel(
      [&](std::size_t c) { first_value[c + 1] = count_tokens(text, bounds[c], bounds[c + 1]); });
  for (std::size_t c = 0; c < chunks; ++c) first_value[c + 1] += first_value[c];
  motion.channel_values.resize(first_value[chunks]);
  std::vector<ChunkResult> results(chunks);
  in_parallel([&](std::size_t c) {
    results[c] = parse_frame_lines(text, bounds[c], bounds[c + 1], width,
                                   motion.channel_values.data() + first_value[c]);
  });

  // Report what a front-to-back reading meets first: a bad line, or a
  // frame line beyond the declared count.
  const auto declared = static_cast<std::size_t>(header.frames);
  std::size_t frames = 0;
  auto fail_at = [&](std::size_t offset, std::size_t line_offset, const std::string& message,
                     bool with_column) -> void {
    const int line = line_of(text, data_start, data_line, line_offset);
    const int column = with_column ? static_cast<int>(offset - line_offset) + 1 : 0;
    throw InputError({motion.source, line, column}, message);
  };
  for (const ChunkResult& chunk : results) {
    const std::size_t error_at = chunk.error ? chunk.error->line_offset : text.size();
    for (std::size_t line_offset : chunk.frame_lines) {
      if (line_offset >= error_at) break;
      if (frames == declared) {
        fail_at(line_offset, line_offset,
                "more frame lines than 'Frames: " + std::to_string(declared) + "' declares (line " +
                    std::to_string(header.frames_line) + ")",
                false);
      }
      ++frames;
    }
    if (const auto& error = chunk.error) {
      if (frames == declared && error->kind != ChunkError::Kind::kTooFewValues) {
        fail_at(error->line_offset, error->line_offset,
                "more frame lines than 'Frames: " + std::to_string(declared) + "' declares (line " +
                    std::to_string(header.frames_line) + ")",
                false);
      }
      std::size_t token_end = error->offset;
      while (token_end < text.size() && !is_space(text[token_end]) && !is_line_end(text[token_end]))
        ++token_end;
      const std::string_view token = text.substr(error->offset, token_end - error->offset);
      std::string message;
      switch (error->kind) {
        case ChunkError::Kind::kNotANumber:
          message = "expected a number, found " + quote(token);
          break;
        case ChunkError::Kind::kOutOfRange:
          message = "value out of range: " + quote(token);
          break;
        case ChunkError::Kind::kTooManyValues:
          message = "frame line has more than the " + std::to_string(width) +
                    " values the CHANNELS declare";
          break;
        case ChunkError::Kind::kTooFewValues:
          message = "frame line has " + std::to_string(error->values) + " values, expected " +
                    std::to_string(width) + " (one per channel)";
          break;
      }
      fail_at(error->offset, error->line_offset, message,
              error->kind != ChunkError::Kind::kTooFewValues);
    }
  }

  // Without errors every token was a value: the slices are full.
  for (std::size_t c = 0; c < chunks; ++c)
    assert(results[c].value_count == first_value[c + 1] - first_value[c]);
  // With no channels a frame line is empty: the declared count is all there is.
  if (width == 0) frames = declared;
  if (frames < declared && warnings) {
    // Name the last complete frame line (or the Frames: line when none is).
    std::size_t last_frame_line = 0;
    for (const ChunkResult& chunk : results)
      if (!chunk.frame_lines.empty()) last_frame_line = chunk.frame_lines.back();
    const int last_line =
        frames == 0 ? header.frames_line : line_of(text, data_start, data_line, last_frame_line);
    warnings->push_back(motion.source + ":" + std::to_string(last_line) +
                        ": warning: the file ends after " + std::to_string(frames) + " of the " +
                        std::to_string(declared) + " frames declared; keeping the complete frames");
  }
  motion.frame_count = static_cast<int>(frames);
}

}  // namespace

Motion read_bvh(std::string_view text, const std::string& file_name,
                std::vector<std::string>* warnings) {
  Motion motion;
  motion.source = file_name;
  Cursor cursor(text, motion.source);
  motion.skeleton = HierarchyReader(cursor).read();
  const MotionHeader header = read_motion_header(cursor);
  motion.frame_time = header.frame_time;
  read_frames(cursor, header, motion, warnings);
  if (motion.frame_count == 0)
    throw InputError({file_name, header.frames_line, 0}, "the motion has no frames");
  return motion;
}

namespace {

// A read-only view of a whole file: mapped where the file is a regular one
// (no copy of a large capture), read into memory otherwise (pipes).
class FileText {
 public:
  explicit FileText(const std::string& path) {
    std::error_code error;
    if (path == "-") {
      owned_.assign(std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>());
      return;
    }
    if (std::filesystem::is_directory(path, error))
      throw InputError({path, 0, 0}, "is a folder, not a motion file");
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) throw InputError({path, 0, 0}, "cannot open the motion file");
    struct stat status {};
    if (::fstat(fd, &status) == 0 && S_ISREG(status.st_mode) && status.st_size > 0) {
      size_ = static_cast<std::size_t>(status.st_size);
      void* mapped = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
      if (mapped != MAP_FAILED) {
        mapped_ = static_cast<const char*>(mapped);
        ::close(fd);
        return;
      }
    }
    size_ = 0;
    char buffer[1 << 16];
    for (ssize_t n; (n = ::read(fd, buffer, sizeof buffer)) != 0;) {
      if (n < 0) {
        if (errno == EINTR) continue;
        ::close(fd);
        throw InputError({path, 0, 0}, "cannot read the motion file");
      }
      owned_.append(buffer, static_cast<std::size_t>(n));
    }
    ::close(fd);
  }
  ~FileText() {
    if (mapped_) ::munmap(const_cast<char*>(mapped_), size_);
  }
  FileText(const FileText&) = delete;
  FileText& operator=(const FileText&) = delete;

  std::string_view text() const { return mapped_ ? std::string_view(mapped_, size_) : owned_; }

 private:
  const char* mapped_ = nullptr;
  std::size_t size_ = 0;
  std::string owned_;
};

}  // namespace

Motion read_bvh_file(const std::string& path, std::vector<std::string>* warnings) {
  const FileText file(path);
  return read_bvh(file.text(), path, warnings);
}

}  // namespace dyncomic
