#include "dyncomic/snapshot/body_side.h"

#include <string>
#include <vector>

#include "dyncomic/common/ascii.h"

namespace dyncomic {
namespace {

bool is_upper(char c) { return c >= 'A' && c <= 'Z'; }
bool is_lower(char c) { return c >= 'a' && c <= 'z'; }

// The words of a joint name: runs of letters, split where a lower-case
// letter is followed by an upper-case one ("LeftArm") and before the last
// capital of a run that a lower-case letter follows ("LHip" → "L", "Hip").
std::vector<std::string> words_of(std::string_view name) {
  std::vector<std::string> words;
  std::string word;
  const auto flush = [&] {
    if (!word.empty()) words.push_back(ascii_lower(word));
    word.clear();
  };
  for (std::size_t i = 0; i < name.size(); ++i) {
    const char c = name[i];
    if (!is_upper(c) && !is_lower(c)) {
      flush();
      continue;
    }
    if (!word.empty()) {
      const char previous = word.back();
      const bool next_lower = i + 1 < name.size() && is_lower(name[i + 1]);
      if ((is_lower(previous) && is_upper(c)) || (is_upper(previous) && is_upper(c) && next_lower))
        flush();
    }
    word += c;
  }
  flush();
  return words;
}

}  // namespace

BodySide side_from_name(std::string_view name) {
  for (const std::string& word : words_of(name)) {
    if (word == "l" || word.starts_with("left")) return BodySide::kLeft;
    if (word == "r" || word.starts_with("right")) return BodySide::kRight;
  }
  return BodySide::kCentre;
}

}  // namespace dyncomic
