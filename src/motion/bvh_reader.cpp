// BVH reader.
//
// The format as found in the wild (docs/motion.md): any channel order, 0–6
// channels on any joint, several ROOTs, `End Site` in any letter case, braces
// on the joint's own line or not, joint names with spaces, tabs, CRLF or lone
// CR line ends, blank lines, a UTF-8 BOM, `Frames:` followed by tabs, numbers
// such as `.0083333` or `1.2E-16`.
//
// Where at least two of the readers users compare us with (Assimp, Blender,
// three.js) load a file and read the same motion from it, this reader loads
// it too, with a one-line warning wherever the data may be off (docs/motion.md
// lists the cases): frame lines beyond the declared count, text after the
// last frame, no final line end, extra values on a frame line, values that
// are not finite, a channel listed twice, a fractional frame count, and, with
// a frame rate given, an unusable frame time. `Frames: 0` is a skeleton only.
//
// The hierarchy is small and read token by token; the motion section is most
// of the file and is read line by line with fast_float. Nothing recurses
// (nesting depth is bounded only by the file), nothing is allocated from a
// declared count before the data backs it.
#include "dyncomic/motion/bvh_reader.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <optional>
#include <span>
#include <thread>

#include <fast_float/fast_float.h>

#include "dyncomic/common/error.h"
#include "dyncomic/motion/frame_sampling.h"
#include "dyncomic/motion/input_file.h"
#include "dyncomic/motion/limits.h"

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

// A frame rate for messages: "20", "29.97".
std::string rate_text(double fps) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", fps);
  return text;
}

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
  HierarchyReader(Cursor& cursor, std::vector<std::string>* warnings)
      : in_(cursor), warnings_(warnings) {}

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
    if (skeleton_.joint_count() >= kMaxJoints) {
      in_.fail(in_.pos(), "more than " + std::to_string(kMaxJoints) +
                              " joints (end sites included): the most one motion may hold");
    }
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
      // Assimp and three.js apply a channel listed twice twice, in the order
      // listed (forward_kinematics.h does too); Blender keeps one of them.
      if (std::find(joint.channels.begin(), joint.channels.end(), *channel) !=
              joint.channels.end() &&
          warnings_) {
        warnings_->push_back(in_.where(name_at).to_string() + ": warning: channel " + quote(name) +
                             " listed twice in joint " + quote(joint.name) +
                             ": both apply, in the order listed");
      }
      joint.channels.push_back(*channel);
    }
    joint.first_channel = skeleton_.channel_count;
    skeleton_.channel_count += count;
  }

  Cursor& in_;
  std::vector<std::string>* warnings_;
  Skeleton skeleton_;
  std::vector<char> offsets_seen_, channels_seen_;
};

// Reads "Frames: N" and "Frame Time: T", the colon attached or not.
struct MotionHeader {
  long long frames = 0;
  int frames_line = 0;
  // The frame time as written; frame_time_usable is false where it is not a
  // positive number of at most kMaxFrameTime seconds (a frame rate given with
  // the request then replaces it, BvhReadOptions::fps).
  double frame_time = 0;
  bool frame_time_usable = false;
  std::string frame_time_text;
  SourceLocation frame_time_at;
};

void expect_colon(Cursor& in, std::string_view& after_keyword) {
  if (!after_keyword.empty() && after_keyword.back() == ':') return;
  in.skip_spaces();
  if (!in.at_end() && in.text()[in.pos()] == ':') in.rewind_to(in.pos() + 1);
}

MotionHeader read_motion_header(Cursor& in, std::vector<std::string>* warnings) {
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
  if (!frames || !std::isfinite(*frames) || *frames < 0)
    in.fail(at, "expected a frame count after 'Frames:', found " + quote(count));
  if (*frames > std::numeric_limits<int>::max())
    in.fail(at, "frame count " + quote(count) + " is out of range");
  // Assimp and three.js read "Frames: 2.5" as 2 frames.
  if (*frames != std::floor(*frames) && warnings) {
    warnings->push_back(in.where(at).to_string() + ": warning: frame count " + quote(count) +
                        " is not a whole number; reading it as " +
                        std::to_string(static_cast<long long>(*frames)));
  }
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
  header.frame_time = *frame_time;
  header.frame_time_usable =
      std::isfinite(*frame_time) && *frame_time > 0 && *frame_time <= kMaxFrameTime;
  header.frame_time_text = std::string(time);
  header.frame_time_at = in.where(at);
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
  enum class Kind { kNotANumber, kTooFewValues };
  Kind kind;
  std::size_t offset;       // of the token (or of the line, for kTooFewValues)
  std::size_t line_offset;  // of the line's start
  std::size_t values = 0;   // kTooFewValues: how many the line had
};

// Something a chunk read and repaired: a value out of range (kept as NaN,
// replaced later) or a frame line with more values than channels (the first
// ones kept). Rare, so kept one by one.
struct Repair {
  std::size_t offset;       // the value, or the first extra value
  std::size_t line_offset;  // its line
  std::size_t values = 0;   // long lines: how many values the line had
};

struct ChunkResult {
  std::size_t value_count = 0;           // values written
  std::vector<std::size_t> frame_lines;  // offset of each frame line's start
  std::optional<ChunkError> error;
  std::vector<Repair> bad_values, long_lines;
};

// White-space-separated tokens in [begin, end): the most values the chunk
// can hold, so that every chunk can parse straight into its slice of the
// motion's values. A token starts at a byte that is not white space after
// one that is; counted without state carried from byte to byte, so that the
// compiler vectorises the loop (this pass is then a small part of reading).
std::size_t count_tokens(std::string_view text, std::size_t begin, std::size_t end) {
  if (begin >= end) return 0;
  // ' ' and '\t', '\n', '\v', '\f', '\r' (9 to 13).
  const auto separator = [](char c) {
    const auto u = static_cast<unsigned char>(c);
    return static_cast<unsigned>(u == ' ' || static_cast<unsigned char>(u - 9) <= 4);
  };
  std::size_t tokens = separator(text[begin]) ^ 1u;
  for (std::size_t p = begin + 1; p < end; ++p)
    tokens += (separator(text[p]) ^ 1u) & separator(text[p - 1]);
  return tokens;
}

// The position after the first line end at or after `p` (LF, CRLF or a lone CR).
std::size_t next_line_start(std::string_view text, std::size_t p) {
  while (p < text.size() && !is_line_end(text[p])) ++p;
  if (p < text.size() && text[p] == '\r') ++p;
  if (p < text.size() && text[p] == '\n') ++p;
  return p;
}

// 10^0 to 10^7, as the divisor of a fraction of up to 7 digits (exact in a double).
constexpr std::array<double, 8> kExactPowersOfTen = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7};

// The digits at `q`, at most 8 of them, read as one 8-byte word at once
// (the eight-digit trick fast_float uses, "SIMD within a register"): how
// many there are before the first other byte, and their value. The caller
// makes sure 8 bytes can be read. A digit byte never borrows nor carries
// into the next, so the lowest flagged byte is the first non-digit.
struct Digits {
  unsigned count;
  std::uint64_t value;
};
Digits eight_digits_at(const char* q) {
  std::uint64_t word;
  std::memcpy(&word, q, sizeof word);
  const std::uint64_t digits = word - 0x3030303030303030u;
  const std::uint64_t not_digit =
      ((word + 0x4646464646464646u) | digits) & 0x8080808080808080u;  // little-endian bytes
  const unsigned count = not_digit ? static_cast<unsigned>(std::countr_zero(not_digit)) / 8 : 8;
  if (count == 0) return {0, 0};
  // The digits moved to the top bytes, zeros (leading zeros) below them,
  // then pairs, then fours, then all eight combined.
  std::uint64_t v = digits << (8 * (8 - count));
  v = v * 10 + (v >> 8);
  v = (((v & 0x000000FF000000FFu) * (100 + (std::uint64_t{1000000} << 32))) +
       (((v >> 16) & 0x000000FF000000FFu) * (1 + (std::uint64_t{10000} << 32)))) >>
      32;
  return {count, static_cast<std::uint32_t>(v)};
}

// The same as integers, to shift the integer part's digits past the fraction's.
constexpr std::array<std::uint64_t, 8> kPowersOfTen = {1,     10,     100,     1000,
                                                       10000, 100000, 1000000, 10000000};

// Where a token that is not a number "stops".
constexpr std::size_t kNotANumber = std::string_view::npos;

// Parses the number token at `p` (< end); returns where it stops, or
// kNotANumber. (Not an optional: GCC returns one through memory, a byte
// store then a word load of it, which stalled the store forwarding of every
// number and took nearly half of the parse.)
//
// Frame lines are plain decimals ("-12.345678"), nearly all of a file's
// bytes. Those with fewer than 8 digits on each side of the point are read
// 8 bytes at a time (eight_digits_at; the two halves do not wait on each
// other, where a digit at a time is a chain of multiplies) and are
// m / 10^k, m their digits' integer (at most 14 digits, so exact), rounded
// once: Clinger's fast path, the one fast_float takes for them too, so the
// correctly rounded value fast_float returns. Anything else (exponents,
// "1.", ".5", longer mantissas, "inf", text, the last bytes of a chunk)
// goes to fast_float.
std::size_t parse_token(std::string_view text, std::size_t p, std::size_t end, double& value) {
  const char* const base = text.data();
  const char* const last = base + end;
  const char* q = base + p;
  const bool negative = *q == '-';
  if (negative || *q == '+') ++q;
  // Both words readable, the point between them; the words' bytes in
  // memory order (little-endian, as on every machine we build for).
  if (std::endian::native == std::endian::little && last - q >= 17) {
    const Digits integer = eight_digits_at(q);
    if (integer.count > 0 && integer.count < 8) {
      const char* r = q + integer.count;
      Digits fraction{0, 0};
      bool plain = true;
      if (*r == '.') {
        fraction = eight_digits_at(r + 1);
        plain = fraction.count > 0 && fraction.count < 8;
        r += 1 + fraction.count;
      }
      if (plain && (is_space(*r) || is_line_end(*r))) {
        // At most 14 digits: well below 2^53, so exact.
        const double magnitude =
            static_cast<double>(integer.value * kPowersOfTen[fraction.count] + fraction.value) /
            kExactPowersOfTen[fraction.count];
        value = negative ? -magnitude : magnitude;
        return static_cast<std::size_t>(r - base);
      }
    }
  }
  const char* first = base + p;
  if (*first == '+') ++first;  // as strtod accepts it
  const auto parsed = fast_float::from_chars(first, last, value);
  const auto stop = static_cast<std::size_t>(parsed.ptr - base);
  if (parsed.ec != std::errc() || (stop < end && !is_space(text[stop]) && !is_line_end(text[stop])))
    return kNotANumber;
  return stop;
}

// Parses the frame lines in [begin, end): each non-blank line holds at least
// `width` numbers. Values that are not finite or beyond kMaxAbsValue are
// written as NaN and listed; values beyond `width` on a line are skipped, as
// Blender and three.js skip them, and listed. Stops at the first error.
// With `out` null the lines are only checked: nothing is written.
ChunkResult parse_frame_lines(std::string_view text, std::size_t begin, std::size_t end,
                              std::size_t width, double* out) {
  ChunkResult result;
  std::size_t p = begin;
  while (p < end) {
    const std::size_t line_start = p;
    std::size_t values = 0;
    for (;;) {
      while (p < end && is_space(text[p])) ++p;
      if (p >= end || is_line_end(text[p])) break;
      const std::size_t token = p;
      double value = 0;
      const std::size_t stop = parse_token(text, p, end, value);
      if (stop == kNotANumber) {
        result.error = ChunkError{ChunkError::Kind::kNotANumber, token, line_start};
        return result;
      }
      if (values < width) {
        if (!std::isfinite(value) || std::abs(value) > kMaxAbsValue) {
          result.bad_values.push_back({token, line_start});
          value = std::numeric_limits<double>::quiet_NaN();
        }
        if (out) out[result.value_count] = value;
        ++result.value_count;
      } else if (values == width) {
        result.long_lines.push_back({token, line_start});
      }
      ++values;
      p = stop;
    }
    if (values > 0) {
      if (values < width) {
        result.error = ChunkError{ChunkError::Kind::kTooFewValues, line_start, line_start, values};
        return result;
      }
      if (values > width) result.long_lines.back().values = values;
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

// The text of the token at `offset`.
std::string_view token_at(std::string_view text, std::size_t offset) {
  std::size_t end = offset;
  while (end < text.size() && !is_space(text[end]) && !is_line_end(text[end])) ++end;
  return text.substr(offset, end - offset);
}

// Whether the line at `p` is blank, and whether it holds at least `width`
// numbers and nothing else (a frame line).
struct LineKind {
  bool blank = true;
  bool frame = false;
};
LineKind classify_line(std::string_view text, std::size_t p, std::size_t width) {
  LineKind kind;
  std::size_t values = 0;
  for (;;) {
    while (p < text.size() && is_space(text[p])) ++p;
    if (p >= text.size() || is_line_end(text[p])) break;
    kind.blank = false;
    double value = 0;
    const std::size_t stop = parse_token(text, p, text.size(), value);
    if (stop == kNotANumber) return kind;
    ++values;
    p = stop;
  }
  kind.frame = !kind.blank && values >= width;
  return kind;
}

// Replaces every NaN (a value out of range) by its channel's value in the
// frame before; before a channel's first good value, by that value (0 when
// it has none).
void hold_previous_values(ChannelValues& values, std::size_t width, std::size_t frames) {
  for (std::size_t c = 0; c < width; ++c) {
    double held = 0;
    for (std::size_t f = 0; f < frames; ++f) {
      if (!std::isnan(values[f * width + c])) {
        held = values[f * width + c];
        break;
      }
    }
    for (std::size_t f = 0; f < frames; ++f) {
      double& value = values[f * width + c];
      if (std::isnan(value))
        value = held;
      else
        held = value;
    }
  }
}

// Reads the frame lines: each non-blank line holds one number per channel.
// Keeps at most the declared frames; what follows them is reported, not read.
// With `sample` (read_bvh_sample), every line is checked alike but only the
// values of sample_frames(frames, sample->count) are kept, their indices in
// sample->frames, the file's frame count in sample->frame_count; returns
// false, having kept nothing, where values out of range need the frames
// before them (hold_previous_values) and so the whole read.
struct FrameSample {
  int count = 0;
  std::vector<int> frames;
  int frame_count = 0;
};
bool read_frames(Cursor& in, const MotionHeader& header, Motion& motion,
                 std::vector<std::string>* warnings, FrameSample* sample = nullptr) {
  const auto width = static_cast<std::size_t>(motion.skeleton.channel_count);
  const std::string_view text = in.text();
  in.next_line();  // frames start on the line after the frame time
  const std::size_t data_start = in.pos();
  const int data_line = in.line();
  const auto declared = static_cast<std::size_t>(header.frames);
  auto warn = [&](std::size_t line_offset, std::size_t offset, const std::string& message) {
    if (!warnings) return;
    const int line = line_of(text, data_start, data_line, line_offset);
    std::string where = motion.source + ":" + std::to_string(line);
    if (offset != std::string_view::npos)
      where += ":" + std::to_string(static_cast<int>(offset - line_offset) + 1);
    warnings->push_back(where + ": warning: " + message);
  };

  // With no channels a frame line is empty: the lines after the frame time
  // are the frames. Counting them, not taking the declared count, bounds
  // the frames by the file, as the values do when there are channels (a
  // 70-byte file declaring 55 million frames held 1.3 GB of poses).
  if (width == 0) {
    std::size_t lines = 0, last_line = data_start;
    for (std::size_t p = data_start; p < text.size() && lines < declared;
         p = next_line_start(text, p)) {
      last_line = p;
      ++lines;
    }
    if (lines < declared && warnings) {
      const int line =
          lines == 0 ? header.frames_line : line_of(text, data_start, data_line, last_line);
      warnings->push_back(motion.source + ":" + std::to_string(line) +
                          ": warning: the file ends after " + std::to_string(lines) + " of the " +
                          std::to_string(declared) +
                          " frames declared (no channels: a frame is an empty line); keeping " +
                          std::to_string(lines));
    }
    motion.frame_count = static_cast<int>(lines);
    if (sample) {
      sample->frame_count = motion.frame_count;
      sample->frames = sample_frames(motion.frame_count, sample->count);
      motion.frame_count = static_cast<int>(sample->frames.size());
    }
    return true;
  }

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
  // into its own slice of the values (no copies, nothing over-allocated
  // beyond the tokens present). A sample only checks the lines here.
  std::vector<std::size_t> first_value(chunks + 1, 0);
  auto in_parallel = [chunks](const auto& work) {
    std::vector<std::jthread> workers;
    for (std::size_t c = 1; c < chunks; ++c) workers.emplace_back(work, c);
    work(std::size_t{0});
  };
  if (!sample) {
    in_parallel(
        [&](std::size_t c) { first_value[c + 1] = count_tokens(text, bounds[c], bounds[c + 1]); });
    for (std::size_t c = 0; c < chunks; ++c) first_value[c + 1] += first_value[c];
    motion.channel_values.resize(first_value[chunks]);
  }
  std::vector<ChunkResult> results(chunks);
  in_parallel([&](std::size_t c) {
    results[c] =
        parse_frame_lines(text, bounds[c], bounds[c + 1], width,
                          sample ? nullptr : motion.channel_values.data() + first_value[c]);
  });

  // Read front to back: a bad line before the declared frames are complete
  // is an error; whatever follows them is left.
  auto fail_at = [&](std::size_t offset, std::size_t line_offset, const std::string& message,
                     bool with_column) -> void {
    const int line = line_of(text, data_start, data_line, line_offset);
    const int column = with_column ? static_cast<int>(offset - line_offset) + 1 : 0;
    throw InputError({motion.source, line, column}, message);
  };
  std::size_t frames = 0;
  std::size_t last_frame_line = std::string_view::npos;
  std::size_t write = 0;                  // values compacted so far
  std::vector<std::size_t> sample_lines;  // a sample: every kept frame line
  std::size_t bad_value_count = 0, long_line_count = 0;
  std::optional<Repair> first_bad_value, first_long_line;
  for (std::size_t c = 0; c < chunks && frames < declared; ++c) {
    const ChunkResult& chunk = results[c];
    const std::size_t error_at = chunk.error ? chunk.error->line_offset : text.size();
    std::size_t chunk_frames = 0;
    for (std::size_t line_offset : chunk.frame_lines) {
      if (line_offset >= error_at || frames == declared) break;
      ++frames, ++chunk_frames;
      if (sample) sample_lines.push_back(line_offset);
      last_frame_line = line_offset;
    }
    const auto kept = [&](const Repair& repair) {
      return last_frame_line != std::string_view::npos && repair.line_offset <= last_frame_line;
    };
    for (const Repair& repair : chunk.bad_values) {
      if (!kept(repair)) break;
      if (!first_bad_value) first_bad_value = repair;
      ++bad_value_count;
    }
    for (const Repair& repair : chunk.long_lines) {
      if (!kept(repair)) break;
      if (!first_long_line) first_long_line = repair;
      ++long_line_count;
    }
    // Move this chunk's kept values after the previous chunk's.
    // (In place, as it is unless blank lines or long lines came before, is
    // no move: a memmove of a range onto itself still reads and writes it.)
    const std::size_t count = sample ? 0 : chunk_frames * width;
    if (first_value[c] != write)
      std::copy_n(motion.channel_values.data() + first_value[c], count,
                  motion.channel_values.data() + write);
    write += count;
    if (frames < declared && chunk.error) {
      const ChunkError& error = *chunk.error;
      if (error.kind == ChunkError::Kind::kNotANumber) {
        fail_at(error.offset, error.line_offset,
                "expected a number, found " + quote(token_at(text, error.offset)), true);
      }
      fail_at(error.offset, error.line_offset,
              "frame line has " + std::to_string(error.values) + " values, expected " +
                  std::to_string(width) + " (one per channel)",
              false);
    }
  }
  if (!sample) {
    motion.channel_values.resize(write);
    motion.channel_values.shrink_to_fit();
    motion.frame_count = static_cast<int>(frames);
  } else {
    if (bad_value_count > 0) return false;
    // Parse the sampled frames' lines again, now keeping their values.
    sample->frame_count = static_cast<int>(frames);
    sample->frames = sample_frames(sample->frame_count, sample->count);
    motion.frame_count = static_cast<int>(sample->frames.size());
    motion.channel_values.resize(sample->frames.size() * width);
    // A frame line ends where the next one starts (only blank lines lie
    // between them); the last one where the kept frames do. Side by side,
    // as the first pass.
    const auto parse_sampled = [&](std::size_t c) {
      const std::size_t n = sample->frames.size();
      for (std::size_t i = n * c / chunks; i < n * (c + 1) / chunks; ++i) {
        const auto f = static_cast<std::size_t>(sample->frames[i]);
        const std::size_t line = sample_lines[f];
        const std::size_t line_end =
            f + 1 < sample_lines.size() ? sample_lines[f + 1] : next_line_start(text, line);
        parse_frame_lines(text, line, line_end, width, motion.channel_values.data() + i * width);
      }
    };
    in_parallel(parse_sampled);
  }

  if (first_long_line) {
    warn(first_long_line->line_offset, std::string_view::npos,
         "frame line has " + std::to_string(first_long_line->values) + " values, more than the " +
             std::to_string(width) + " the CHANNELS declare; keeping the first " +
             std::to_string(width) +
             (long_line_count > 1 ? " (" + std::to_string(long_line_count) + " such lines)" : ""));
  }
  if (first_bad_value) {
    hold_previous_values(motion.channel_values, width, frames);
    warn(first_bad_value->line_offset, first_bad_value->offset,
         "value out of range: " + quote(token_at(text, first_bad_value->offset)) +
             (bad_value_count > 1 ? " (" + std::to_string(bad_value_count) + " such values)" : "") +
             "; replaced by its channel's value in the frame before");
  }

  if (frames < declared) {
    if (warnings) {
      // Name the last complete frame line (or the Frames: line when none is).
      const int last_line =
          frames == 0 ? header.frames_line : line_of(text, data_start, data_line, last_frame_line);
      warnings->push_back(motion.source + ":" + std::to_string(last_line) +
                          ": warning: the file ends after " + std::to_string(frames) + " of the " +
                          std::to_string(declared) +
                          " frames declared; keeping the complete frames");
    }
    return true;
  }

  // The declared frames are complete: say what follows them. Assimp and
  // three.js read exactly the declared frames and ignore the rest.
  std::size_t extra_frames = 0;
  std::size_t first_extra = std::string_view::npos, first_text = std::string_view::npos;
  // Where the kept frames end, from the last of them alone (found for every
  // line, it would scan each line a second time).
  const std::size_t kept_end = last_frame_line == std::string_view::npos
                                   ? data_start
                                   : next_line_start(text, last_frame_line);
  for (std::size_t p = kept_end; p < text.size(); p = next_line_start(text, p)) {
    const LineKind kind = classify_line(text, p, width);
    if (kind.blank) continue;
    if (!kind.frame) {
      first_text = p;
      break;
    }
    if (extra_frames++ == 0) first_extra = p;
  }
  const std::string frames_declared = "'Frames: " + std::to_string(declared) + "' (line " +
                                      std::to_string(header.frames_line) + ")";
  if (first_text != std::string_view::npos) {
    std::size_t line_end = first_text;
    while (line_end < text.size() && !is_line_end(text[line_end])) ++line_end;
    std::string_view shown = text.substr(first_text, line_end - first_text);
    while (!shown.empty() && is_space(shown.front())) shown.remove_prefix(1);
    while (!shown.empty() && is_space(shown.back())) shown.remove_suffix(1);
    warn(first_text, std::string_view::npos,
         "text after the last of the " + std::to_string(declared) + " frames " + frames_declared +
             " is ignored: " + quote(shown) +
             (extra_frames > 0 ? " (after " + std::to_string(extra_frames) + " more frame line" +
                                     (extra_frames == 1 ? "" : "s") + ")"
                               : ""));
  } else if (extra_frames > 0) {
    warn(first_extra, std::string_view::npos,
         std::to_string(extra_frames) + " frame line" + (extra_frames == 1 ? "" : "s") +
             " more than " + frames_declared + " declares; keeping the " +
             std::to_string(declared) + " declared frames");
  } else if (frames > 0 && !text.empty() && !is_line_end(text.back())) {
    // The last line may have been cut short when the file was written.
    warn(last_frame_line, std::string_view::npos,
         "the file does not end with a line end: its last frame may be cut short");
  }
  return true;
}

// Reads the hierarchy and the motion header into `motion` (skeleton, frame
// time, the Frames: line); the cursor is left on the frame time's line.
MotionHeader read_head(Cursor& cursor, Motion& motion, std::vector<std::string>* warnings,
                       const BvhReadOptions& options) {
  motion.skeleton = HierarchyReader(cursor, warnings).read();
  const MotionHeader header = read_motion_header(cursor, warnings);
  motion.frames_line = header.frames_line;
  if (options.fps) {
    if (!header.frame_time_usable && warnings) {
      warnings->push_back(header.frame_time_at.to_string() + ": warning: frame time " +
                          quote(header.frame_time_text) + " is not usable; using the frame rate " +
                          "given (" + rate_text(*options.fps) + " fps)");
    }
    motion.frame_time = 1.0 / *options.fps;
  } else if (!header.frame_time_usable) {
    const std::string hint = "; give the frame rate to read the file anyway";
    if (header.frame_time > kMaxFrameTime) {
      throw InputError(header.frame_time_at,
                       "frame time " + quote(header.frame_time_text) +
                           " is out of range (at most 60 seconds)" + hint,
                       "fps");
    }
    throw InputError(header.frame_time_at,
                     "frame time must be positive, found " + quote(header.frame_time_text) + hint,
                     "fps");
  } else {
    motion.frame_time = header.frame_time;
  }
  return header;
}

}  // namespace

Motion read_bvh(std::string_view text, const std::string& file_name,
                std::vector<std::string>* warnings, const BvhReadOptions& options) {
  Motion motion;
  motion.source = file_name;
  Cursor cursor(text, motion.source);
  const MotionHeader header = read_head(cursor, motion, warnings, options);
  read_frames(cursor, header, motion, warnings);
  return motion;
}

Motion read_bvh_file(const std::string& path, std::vector<std::string>* warnings,
                     const BvhReadOptions& options) {
  const InputFile file(path);
  return read_bvh(file.bytes(), path, warnings, options);
}

BvhSample read_bvh_sample(std::string_view text, const std::string& file_name, int count,
                          std::vector<std::string>* warnings, const BvhReadOptions& options) {
  BvhSample sample;
  {
    // The warnings are the caller's only if the sample stands.
    std::vector<std::string> own;
    std::vector<std::string>* const collect = warnings ? &own : nullptr;
    sample.motion.source = file_name;
    Cursor cursor(text, sample.motion.source);
    const MotionHeader header = read_head(cursor, sample.motion, collect, options);
    FrameSample frames{count, {}, 0};
    if (read_frames(cursor, header, sample.motion, collect, &frames)) {
      if (warnings) warnings->insert(warnings->end(), own.begin(), own.end());
      sample.frames = std::move(frames.frames);
      sample.frame_count = frames.frame_count;
      return sample;
    }
  }
  // Values out of range take their channel's value in the frame before,
  // which may be any frame: read them all, then keep the sample's.
  Motion full = read_bvh(text, file_name, warnings, options);
  sample.frame_count = full.frame_count;
  sample.frames = sample_frames(full.frame_count, count);
  const auto width = static_cast<std::size_t>(full.skeleton.channel_count);
  sample.motion.channel_values.clear();
  sample.motion.channel_values.reserve(sample.frames.size() * width);
  for (const int f : sample.frames) {
    const std::span<const double> values = full.frame(f);
    sample.motion.channel_values.insert(sample.motion.channel_values.end(), values.begin(),
                                        values.end());
  }
  sample.motion.skeleton = std::move(full.skeleton);
  sample.motion.frame_time = full.frame_time;
  sample.motion.frames_line = full.frames_line;
  sample.motion.frame_count = static_cast<int>(sample.frames.size());
  return sample;
}

BvhSample read_bvh_sample_file(const std::string& path, int count,
                               std::vector<std::string>* warnings, const BvhReadOptions& options) {
  const InputFile file(path);
  return read_bvh_sample(file.bytes(), path, count, warnings, options);
}

}  // namespace dyncomic
