// A cut of the snapshot tree: a full-frame comic (§5.3).
#pragma once

#include <vector>

namespace dyncomic {

// Node indices into SnapshotTree::nodes, in time order, whose frame ranges
// tile all frames of the motion exactly once.
struct Cut {
  std::vector<int> nodes;

  int panel_count() const { return static_cast<int>(nodes.size()); }
  friend bool operator==(const Cut&, const Cut&) = default;
};

}  // namespace dyncomic
