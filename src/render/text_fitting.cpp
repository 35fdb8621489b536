#include "dyncomic/render/text_fitting.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace dyncomic {
namespace {

// Size steps: a quarter point is below what a reader notices between captions.
constexpr double kSizeStep = 0.25;
constexpr std::string_view kEllipsis = "\xE2\x80\xA6";  // U+2026

// Byte length of the UTF-8 sequence starting with `lead`.
std::size_t sequence_length(unsigned char lead) {
  if (lead < 0x80) return 1;
  if ((lead & 0xE0) == 0xC0) return 2;
  if ((lead & 0xF0) == 0xE0) return 3;
  if ((lead & 0xF8) == 0xF0) return 4;
  return 1;
}

char32_t code_point(std::string_view s, std::size_t at) {
  const auto lead = static_cast<unsigned char>(s[at]);
  const std::size_t n = std::min(sequence_length(lead), s.size() - at);
  char32_t c = n == 1 ? lead : n == 2 ? (lead & 0x1Fu) : n == 3 ? (lead & 0x0Fu) : (lead & 0x07u);
  for (std::size_t k = 1; k < n; ++k)
    c = (c << 6) | (static_cast<unsigned char>(s[at + k]) & 0x3Fu);
  return c;
}

// Ideographs, kana and Hangul: lines may break between any two of them.
bool breaks_around(char32_t c) {
  return (c >= 0x2E80 && c <= 0x9FFF) || (c >= 0xAC00 && c <= 0xD7AF) ||
         (c >= 0xF900 && c <= 0xFAFF) || (c >= 0xFF00 && c <= 0xFFEF) ||
         (c >= 0x20000 && c <= 0x3FFFF);
}

bool is_combining(char32_t c) {
  return (c >= 0x0300 && c <= 0x036F) || (c >= 0x20D0 && c <= 0x20FF) ||
         (c >= 0xFE00 && c <= 0xFE2F) || c == 0x200D || c == 0x3099 || c == 0x309A;
}

// Pieces of a paragraph between break opportunities: words (spaces dropped
// at breaks, kept as `space_before`) and single CJK characters.
struct Piece {
  std::string text;
  bool space_before = false;
};

std::vector<Piece> split_pieces(std::string_view paragraph) {
  std::vector<Piece> pieces;
  bool space = false;
  bool open = false;  // the last piece can still grow
  for (std::size_t i = 0; i < paragraph.size();) {
    const std::size_t n =
        std::min(sequence_length(static_cast<unsigned char>(paragraph[i])), paragraph.size() - i);
    const char32_t c = code_point(paragraph, i);
    const std::string_view bytes = paragraph.substr(i, n);
    i += n;
    if (c == ' ' || c == '\t') {
      space = true;
      open = false;
      continue;
    }
    if (is_combining(c) && !pieces.empty()) {
      pieces.back().text.append(bytes);
      continue;
    }
    if (breaks_around(c)) {
      pieces.push_back({std::string(bytes), space && !pieces.empty()});
      open = false;
    } else if (open) {
      pieces.back().text.append(bytes);
    } else {
      pieces.push_back({std::string(bytes), space && !pieces.empty()});
      open = true;
    }
    space = false;
  }
  return pieces;
}

class Fitter {
 public:
  Fitter(const TextBox& box, const MeasureText& measure) : box_(box), measure_(measure) {}

  double width(const std::string& s) {
    const auto found = widths_.find(s);
    if (found != widths_.end()) return found->second;
    return widths_.emplace(s, measure_(s)).first->second;
  }

  // Greedy lines of one paragraph at `size`; a piece wider than a line is cut
  // between characters. Stops once `lines` holds more than `max_lines`: the
  // caller keeps no more than that, so what follows cannot change its
  // result, and a caption of a 100,000-character word costs the lines it
  // shows, not its length times its lines. Returns false when it stopped.
  bool wrap(std::string_view paragraph, double size, std::size_t max_lines,
            std::vector<std::string>& lines) {
    const double limit = box_.width / size;
    std::string line;
    for (const Piece& piece : split_pieces(paragraph)) {
      std::string candidate = line;
      if (!line.empty() && piece.space_before) candidate += ' ';
      candidate += piece.text;
      if (line.empty() || width(candidate) <= limit) {
        line = std::move(candidate);
      } else {
        lines.push_back(std::move(line));
        if (lines.size() > max_lines) return false;
        line = piece.text;
      }
      // A single piece too wide: cut it where it overflows, measuring
      // prefixes only (never the whole rest of a long word again).
      if (width(line) <= limit) continue;
      while (true) {
        std::size_t cut = 0;
        for (std::size_t i = 0; i < line.size();) {
          const std::size_t n = sequence_length(static_cast<unsigned char>(line[i]));
          std::size_t next = std::min(i + n, line.size());
          while (next < line.size() && is_combining(code_point(line, next)))
            next += sequence_length(static_cast<unsigned char>(line[next]));
          if (cut > 0 && width(line.substr(0, next)) > limit) break;
          cut = next;
          i = next;
        }
        if (cut >= line.size()) break;  // the rest fits, or one character alone is too wide
        lines.push_back(line.substr(0, cut));
        if (lines.size() > max_lines) return false;
        line.erase(0, cut);
      }
    }
    lines.push_back(std::move(line));
    return lines.size() <= max_lines;
  }

  // All paragraphs, stopping as wrap() does.
  std::vector<std::string> wrap_all(std::string_view text, double size, std::size_t max_lines) {
    std::vector<std::string> lines;
    std::size_t start = 0;
    while (true) {
      const std::size_t end = text.find('\n', start);
      if (!wrap(text.substr(start,
                            end == std::string_view::npos ? std::string_view::npos : end - start),
                size, max_lines, lines))
        break;
      if (end == std::string_view::npos) break;
      start = end + 1;
    }
    return lines;
  }

  // The most lines of `size` the box holds (fits() refuses more).
  std::size_t max_lines(double size) const {
    const double lines = std::floor((box_.height + 1e-9) / (size * box_.line_spacing));
    return lines < 1 ? 0 : static_cast<std::size_t>(std::min(lines, 1e6));
  }

  bool fits(const std::vector<std::string>& lines, double size) {
    if (static_cast<double>(lines.size()) * size * box_.line_spacing > box_.height + 1e-9)
      return false;
    return std::all_of(lines.begin(), lines.end(),
                       [&](const std::string& l) { return width(l) * size <= box_.width + 1e-9; });
  }

 private:
  const TextBox& box_;
  const MeasureText& measure_;
  std::map<std::string, double, std::less<>> widths_;
};

}  // namespace

FittedText fit_text(std::string_view text, const TextBox& box, const MeasureText& measure) {
  FittedText result;
  if (box.width <= 0 || box.height <= 0 || box.max_size <= 0) {
    result.size = std::max(box.min_size, 0.0);
    result.truncated = !text.empty();
    return result;
  }
  Fitter fitter(box, measure);
  const double min_size = std::min(box.min_size, box.max_size);
  const int steps = static_cast<int>(std::floor((box.max_size - min_size) / kSizeStep + 1e-9));
  for (int k = 0; k <= steps; ++k) {
    const double size = k == steps ? min_size : box.max_size - k * kSizeStep;
    std::vector<std::string> lines = fitter.wrap_all(text, size, fitter.max_lines(size));
    if (fitter.fits(lines, size)) {
      result.size = size;
      result.lines = std::move(lines);
      return result;
    }
  }
  // Nothing fits: keep what does at the smallest size; a box lower than one
  // line shrinks the size to its height instead.
  double size = std::min(min_size, box.height / box.line_spacing);
  const auto keep = static_cast<std::size_t>(
      std::max(1.0, std::floor(box.height / (size * box.line_spacing) + 1e-9)));
  std::vector<std::string> lines = fitter.wrap_all(text, size, keep);
  if (lines.size() > keep || !fitter.fits(lines, size)) {
    result.truncated = true;
    lines.resize(std::min(lines.size(), keep));
    std::string& last = lines.back();
    const double limit = box.width / size;
    // Drop characters from the end until the line with "…" fits.
    while (!last.empty() && fitter.width(last + std::string(kEllipsis)) > limit) {
      std::size_t cut = last.size() - 1;
      while (cut > 0 && (static_cast<unsigned char>(last[cut]) & 0xC0) == 0x80) --cut;
      last.erase(cut);
    }
    while (!last.empty() && last.back() == ' ') last.pop_back();
    if (fitter.width(last + std::string(kEllipsis)) <= limit) last += kEllipsis;
  }
  result.size = size;
  result.lines = std::move(lines);
  return result;
}

}  // namespace dyncomic
