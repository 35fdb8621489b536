#include "dyncomic/compose/cut_ranges.h"

#include <gtest/gtest.h>

#include "dyncomic/common/error.h"
#include "dyncomic/compose/complexity_cuts.h"

#include "synthetic_tree.h"

namespace dyncomic {
namespace {

using testing::random_tree;
using testing::tree_from_merges;

// Frames 0–9 | 10–19 | 20–29 | 30–39 in leaves 0–3; 4 = 0+1, 5 = 2+3, 6 = 4+5.
SnapshotTree four_leaves() {
  return tree_from_merges({10, 10, 10, 10}, {1, 1, 1, 1}, {{0, 0.2, 2}, {1, 0.6, 2}, {0, 0.9, 4}});
}

std::string request_error_of(const SnapshotTree& tree, const std::string& spec) {
  try {
    cut_of_ranges(tree, parse_cut_ranges(spec));
  } catch (const RequestError& e) {
    EXPECT_EQ(e.field(), "cut");
    return e.message();
  }
  ADD_FAILURE() << spec << " was accepted";
  return "";
}

TEST(CutRanges, ParsesRangesSeparatedByCommasSpacesAndComments) {
  const std::vector<FrameRange> expected = {{0, 120}, {121, 300}, {301, 779}};
  EXPECT_EQ(parse_cut_ranges("0-120,121-300,301-779"), expected);
  EXPECT_EQ(parse_cut_ranges("# walk.bvh, 3 panels\n0-120\n121-300, 301-779 # end\n", "plan.txt"),
            expected);
  EXPECT_EQ(cut_ranges_text(expected), "0-120,121-300,301-779");
}

TEST(CutRanges, MalformedTextIsARequestOrAnInputErrorAtItsLine) {
  for (const char* bad : {"", "0-", "-5", "0-12x", "12-3", "a-b", "0-1;2-3", "0--3", ",,"}) {
    SCOPED_TRACE(bad);
    EXPECT_THROW(parse_cut_ranges(bad), RequestError);
  }
  try {
    parse_cut_ranges("# plan\n0-10\n11-x\n", "plan.txt");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, "plan.txt");
    EXPECT_EQ(e.where().line, 3);
    EXPECT_EQ(e.where().column, 4);
  }
}

TEST(CutRanges, EveryCutOfTheSequenceReadsBackFromItsRanges) {
  std::mt19937 rng(12);
  for (int trial = 0; trial < 20; ++trial) {
    const SnapshotTree tree = random_tree(rng, {.leaves = 1 + trial * 3});
    for (const Cut& cut : cut_sequence(tree)) {
      const std::vector<FrameRange> ranges = cut_ranges(tree, cut);
      EXPECT_EQ(cut_of_ranges(tree, parse_cut_ranges(cut_ranges_text(ranges))), cut);
    }
  }
}

TEST(CutRanges, AHandPickedCutNeedNotBeInTheSequence) {
  // 0, 1 and 5: node 4 expanded, 5 not — not a cut the lengthening rule gives
  // (it expands 5 before 4), but a full-frame comic all the same.
  const SnapshotTree tree = four_leaves();
  EXPECT_EQ(cut_of_ranges(tree, parse_cut_ranges("0-9,10-19,20-39")).nodes,
            (std::vector<int>{0, 1, 5}));
}

TEST(CutRanges, RangesThatAreNoNodeOrDoNotTileAreRefusedNamingTheNearestNodes) {
  const SnapshotTree tree = four_leaves();
  EXPECT_EQ(request_error_of(tree, "0-9,10-24,25-39"),
            "frames 10-24 are not a node of the motion's snapshot tree; the nearest nodes are "
            "10-19, 0-19, 20-29");
  EXPECT_NE(request_error_of(tree, "0-9,20-39").find("should start at frame 10"),
            std::string::npos);
  EXPECT_NE(request_error_of(tree, "0-19").find("to the last (39)"), std::string::npos);
  EXPECT_NE(request_error_of(tree, "0-39,40-49").find("go past the motion's last frame (39)"),
            std::string::npos);
}

}  // namespace
}  // namespace dyncomic
