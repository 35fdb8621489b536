#include "dyncomic/compose/cut_selection.h"

#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <string>

#include "dyncomic/common/error.h"

namespace dyncomic {

Cut cut_at_preferred_frames(const SnapshotTree& tree, Cut cut, std::span<const int> frames,
                            int tolerance) {
  // Every node boundary of the tree: the frames where a node's range starts.
  std::vector<int> boundaries;
  boundaries.reserve(tree.nodes.size());
  for (const SnapshotNode& node : tree.nodes) boundaries.push_back(node.snapshot.range.first);
  std::sort(boundaries.begin(), boundaries.end());
  boundaries.erase(std::unique(boundaries.begin(), boundaries.end()), boundaries.end());
  for (const int frame : frames) {
    // The nearest boundary; the earlier on ties.
    const auto after = std::lower_bound(boundaries.begin(), boundaries.end(), frame);
    int best = -1;
    if (after != boundaries.end()) best = *after;
    if (after != boundaries.begin() && (best < 0 || frame - *std::prev(after) <= best - frame))
      best = *std::prev(after);
    // Frame 0 starts the comic already: no cut to make there.
    if (best <= 0 || std::abs(best - frame) > tolerance) continue;
    // Split the panel across `best` down the tree until a panel starts there.
    while (true) {
      const auto across = std::find_if(cut.nodes.begin(), cut.nodes.end(), [&](int node) {
        const FrameRange range = tree.nodes[static_cast<std::size_t>(node)].snapshot.range;
        return range.first < best && best <= range.last;
      });
      if (across == cut.nodes.end()) break;
      const SnapshotNode& node = tree.nodes[static_cast<std::size_t>(*across)];
      if (node.is_leaf()) break;  // cannot happen: `best` starts some node below
      const auto at = cut.nodes.erase(across);
      cut.nodes.insert(at, {node.children[0], node.children[1]});
    }
  }
  return cut;
}

std::vector<int> parse_panel_selection(std::string_view text) {
  const auto fail = [&](const std::string& why) -> std::vector<int> {
    throw RequestError("panels_only", std::string(text), why);
  };
  constexpr const char* kExpected = "expected panel numbers and ranges, as in 3,5-7";
  // The selection's numbers, bounded so a range like 1-999999999 cannot
  // make a list of a billion numbers: no comic has this many panels.
  constexpr int kMaxPanelNumber = 1000000;
  std::vector<int> numbers;
  std::size_t at = 0;
  if (text.empty()) return fail(kExpected);
  while (at <= text.size()) {
    const std::size_t comma = std::min(text.find(',', at), text.size());
    const std::string_view item = text.substr(at, comma - at);
    const std::size_t dash = item.find('-');
    const auto number = [&](std::string_view digits) {
      int value = 0;
      const auto [end, error] =
          std::from_chars(digits.data(), digits.data() + digits.size(), value);
      if (digits.empty() || error != std::errc() || end != digits.data() + digits.size())
        fail(kExpected);
      if (value < 1) fail("panels are numbered from 1");
      if (value > kMaxPanelNumber) fail("no comic has this many panels");
      return value;
    };
    const int first = number(item.substr(0, dash));
    const int last = dash == std::string_view::npos ? first : number(item.substr(dash + 1));
    if (last < first) fail("a range A-B needs A <= B");
    for (int n = first; n <= last; ++n) numbers.push_back(n);
    at = comma + 1;
  }
  std::sort(numbers.begin(), numbers.end());
  numbers.erase(std::unique(numbers.begin(), numbers.end()), numbers.end());
  return numbers;
}

}  // namespace dyncomic
