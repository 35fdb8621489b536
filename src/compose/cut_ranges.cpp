#include "dyncomic/compose/cut_ranges.h"

#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <map>
#include <utility>

#include "dyncomic/common/error.h"
#include "dyncomic/common/text_location.h"

namespace dyncomic {
namespace {

std::string range_text(const FrameRange& range) {
  return std::to_string(range.first) + "-" + std::to_string(range.last);
}

bool is_separator(char c) { return c == ',' || c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

}  // namespace

std::vector<FrameRange> parse_cut_ranges(std::string_view text, const std::string& file) {
  const auto fail = [&](std::size_t offset, const std::string& message) -> void {
    if (file.empty()) throw RequestError("cut", std::string(text), message);
    throw InputError(location_at(text, offset, file), message);
  };
  std::vector<FrameRange> ranges;
  std::size_t at = 0;
  const auto read_frame = [&](int& frame) {
    const char* begin = text.data() + at;
    const char* end = text.data() + text.size();
    const auto [stop, error] = std::from_chars(begin, end, frame);
    if (error != std::errc() || stop == begin || frame < 0) {
      fail(at, "expected a frame number (0 or more) at '" +
                   std::string(text.substr(at, std::min<std::size_t>(12, text.size() - at))) +
                   "'; a cut is ranges FIRST-LAST separated by commas, as 0-120,121-300");
    }
    at = static_cast<std::size_t>(stop - text.data());
  };
  while (at < text.size()) {
    if (is_separator(text[at])) {
      ++at;
      continue;
    }
    if (text[at] == '#') {
      while (at < text.size() && text[at] != '\n') ++at;
      continue;
    }
    const std::size_t start = at;
    FrameRange range;
    read_frame(range.first);
    if (at >= text.size() || text[at] != '-')
      fail(at, "expected '-' after frame " + std::to_string(range.first) +
                   " (a range is FIRST-LAST, as 0-120)");
    ++at;
    read_frame(range.last);
    if (at < text.size() && !is_separator(text[at]) && text[at] != '#')
      fail(at, "expected ',' after the range " + range_text(range));
    if (range.last < range.first)
      fail(start, "the range " + range_text(range) + " ends before it starts");
    ranges.push_back(range);
  }
  if (ranges.empty()) fail(0, "no frame ranges: a cut is FIRST-LAST ranges, as 0-120,121-300");
  return ranges;
}

std::string cut_ranges_text(std::span<const FrameRange> ranges) {
  std::string text;
  for (const FrameRange& range : ranges) text += (text.empty() ? "" : ",") + range_text(range);
  return text;
}

std::vector<FrameRange> cut_ranges(const SnapshotTree& tree, const Cut& cut) {
  std::vector<FrameRange> ranges;
  ranges.reserve(cut.nodes.size());
  for (const int node : cut.nodes) ranges.push_back(tree.nodes[node].snapshot.range);
  return ranges;
}

Cut cut_of_ranges(const SnapshotTree& tree, std::span<const FrameRange> ranges) {
  const std::string given = cut_ranges_text(ranges);
  // A node's range is unique: a parent's range strictly contains its children's.
  std::map<std::pair<int, int>, int> node_of;
  for (std::size_t i = 0; i < tree.nodes.size(); ++i) {
    const FrameRange& r = tree.nodes[i].snapshot.range;
    node_of.emplace(std::pair(r.first, r.last), static_cast<int>(i));
  }
  Cut cut;
  int next_frame = 0;
  for (const FrameRange& range : ranges) {
    if (range.first != next_frame) {
      throw RequestError("cut", given,
                         "the range " + range_text(range) + " should start at frame " +
                             std::to_string(next_frame) +
                             ": the ranges must cover every frame once, in order, from 0 to " +
                             std::to_string(tree.frame_count - 1));
    }
    if (range.last >= tree.frame_count) {
      throw RequestError("cut", given,
                         "frames " + range_text(range) + " go past the motion's last frame (" +
                             std::to_string(tree.frame_count - 1) + ")");
    }
    const auto found = node_of.find({range.first, range.last});
    if (found == node_of.end()) {
      // The nodes whose boundaries are closest to the range's.
      std::vector<std::pair<long, FrameRange>> near;
      for (const SnapshotNode& node : tree.nodes) {
        const FrameRange& r = node.snapshot.range;
        near.push_back(
            {std::labs(long{r.first} - range.first) + std::labs(long{r.last} - range.last), r});
      }
      const auto count = std::min<std::size_t>(kNearestNodesNamed, near.size());
      std::partial_sort(near.begin(), near.begin() + static_cast<std::ptrdiff_t>(count), near.end(),
                        [](const auto& a, const auto& b) {
                          if (a.first != b.first) return a.first < b.first;
                          return std::pair(a.second.first, a.second.last) <
                                 std::pair(b.second.first, b.second.last);
                        });
      std::string names;
      for (std::size_t i = 0; i < count; ++i)
        names += (i == 0 ? "" : ", ") + range_text(near[i].second);
      throw RequestError(
          "cut", given,
          "frames " + range_text(range) +
              " are not a node of the motion's snapshot tree; the nearest nodes are " + names);
    }
    cut.nodes.push_back(found->second);
    next_frame = range.last + 1;
  }
  if (next_frame != tree.frame_count) {
    throw RequestError("cut", given,
                       "the ranges end at frame " + std::to_string(next_frame - 1) +
                           "; they must cover every frame, to the last (" +
                           std::to_string(tree.frame_count - 1) + ")");
  }
  return cut;
}

}  // namespace dyncomic
