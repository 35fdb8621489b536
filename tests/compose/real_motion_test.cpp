// Composition on the snapshot trees of every motion under ../shared/data
// (docs/composition.md): every mode tiles all frames in order inside the
// margins without overlaps, --panels N gives N panels for every N, larger
// pages never get fewer panels, time bars are locally optimal, the comics of
// k panels are balanced and a long capture (cmu-131 end to end) has a shallow
// tree.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <numeric>

#include <gtest/gtest.h>

#include "dyncomic/compose/complexity_cuts.h"
#include "dyncomic/compose/page_planner.h"
#include "dyncomic/compose/panel_width.h"
#include "dyncomic/compose/row_wrapping.h"
#include "dyncomic/compose/timebar.h"
#include "dyncomic/tree/tree_builder.h"
#include "dyncomic/tree/tree_json.h"

#include "layout_checks.h"
#include "support/motion_files.h"
#include "support/shared_data.h"
#include "synthetic_tree.h"

namespace dyncomic {
namespace {

using testing::expect_valid_layout;
using testing::neighbours;
using testing::panels_in_order;
using Mode = PlanRequest::Mode;

struct RealTree {
  std::string name;  // relative to ../shared/data
  SnapshotTree tree;
};

// Every motion's tree, built once for the whole suite (a few seconds in all).
const std::vector<RealTree>& real_trees() {
  static const std::vector<RealTree> trees = [] {
    std::vector<RealTree> result;
    const auto root = testing::shared_data_dir();
    for (const auto& path : testing::shared_bvh_files()) {
      const Poses poses = testing::load_poses(path);
      result.push_back({std::filesystem::relative(path, root).string(),
                        build_snapshot_tree(poses, analyze_body(poses))});
    }
    return result;
  }();
  return trees;
}

int panel_count(const PageLayout& layout) {
  return static_cast<int>(panels_in_order(layout).size());
}

// The pages the tests plan on: A4 (the default), US Letter landscape with a
// header and a footer, and a small page with tall panels.
std::vector<std::pair<std::string, PageGeometry>> pages() {
  PageGeometry letter;
  letter.width = 792;
  letter.height = 612;
  letter.header_height = 24;
  letter.footer_height = 18;
  PageGeometry small;
  small.width = 420;
  small.height = 595;
  small.panel_height = 160;
  small.margin_left = small.margin_right = 20;
  return {{"A4", PageGeometry{}}, {"Letter landscape", letter}, {"A5 tall panels", small}};
}

TEST(RealMotions, EveryModeTilesAllFramesInsideTheMargins) {
  DYNCOMIC_REQUIRE_SHARED_DATA();
  ASSERT_GE(real_trees().size(), 180u);
  std::map<std::string, int> plans;
  int fit_rows_shrunk_more = 0;
  double least_fit_scale = 1;
  for (const RealTree& real : real_trees()) {
    SCOPED_TRACE(real.name);
    const SnapshotTree& tree = real.tree;
    for (const auto& [page_name, g] : pages()) {
      SCOPED_TRACE(page_name);
      std::vector<PlanRequest> requests = {
          {},
          {.mode = Mode::kFit},
          {.mode = Mode::kThreshold, .threshold = 1.0},
          {.mode = Mode::kThreshold, .threshold = 2.5},
          {.mode = Mode::kTimebar, .timebar_width = g.content_width()},
          {.mode = Mode::kTimebar, .timebar_width = g.content_width() / 3}};
      for (int n = 1; n <= tree.leaf_count(); ++n)
        requests.push_back({.mode = Mode::kPanels, .panels = n});
      for (const PlanRequest& request : requests) {
        SCOPED_TRACE(plan_mode_name(request.mode) + " " + std::to_string(request.panels));
        const PageLayout layout = plan_pages(tree, g, request);
        expect_valid_layout(tree, layout);
        ++plans[layout.mode];
        if (request.mode == Mode::kPanels) {
          EXPECT_EQ(panel_count(layout), request.panels);
        }
        if (request.mode == Mode::kTimebar) {
          ASSERT_EQ(layout.pages.size(), 1u);
          ASSERT_EQ(layout.pages[0].rows.size(), 1u);
          EXPECT_EQ(layout.pages[0].rows[0].width, request.timebar_width);
        }
        if (request.mode == Mode::kFit) {
          EXPECT_EQ(layout.pages.size(), 1u);
        }
        // Justification stays within its bounds: stretching at most
        // kMaxRowStretch always, shrinking at most to kMinRowScale wherever the
        // row count is free (a --fit page's given rows may shrink more).
        if (request.mode == Mode::kTimebar) continue;
        for (const PageLayoutPage& page : layout.pages) {
          for (const RowLayout& row : page.rows) {
            double natural = 0, placed = 0;
            for (const PanelPlacement& p : row.panels) {
              natural += p.natural_width;
              placed += p.panel.w;
            }
            const double scale = placed / natural;
            EXPECT_LE(scale, kMaxRowStretch * (1 + 1e-12));
            if (request.mode != Mode::kFit) {
              EXPECT_GE(scale, kMinRowScale * (1 - 1e-12));
            } else if (scale < kMinRowScale) {
              ++fit_rows_shrunk_more;
              least_fit_scale = std::min(least_fit_scale, scale);
            }
          }
        }
        if (::testing::Test::HasFailure()) return;
      }
    }
  }
  std::cout << "plans checked:";
  for (const auto& [mode, count] : plans) std::cout << " " << mode << " " << count;
  std::cout << "; fit rows shrunk below " << kMinRowScale << ": " << fit_rows_shrunk_more
            << " (least " << least_fit_scale << ")\n";
}

TEST(RealMotions, ComicsLongerThanAPageSpreadOverPages) {
  DYNCOMIC_REQUIRE_SHARED_DATA();
  int multi_page = 0;
  for (const RealTree& real : real_trees()) {
    SCOPED_TRACE(real.name);
    PageGeometry g;  // A5-sized pages hold few rows, so long motions need several
    g.width = 420;
    g.height = 595;
    const PageLayout layout =
        plan_pages(real.tree, g, {.mode = Mode::kPanels, .panels = real.tree.leaf_count()});
    expect_valid_layout(real.tree, layout);
    std::size_t fewest = 1000, most = 0, rows = 0;
    for (const PageLayoutPage& page : layout.pages) {
      fewest = std::min(fewest, page.rows.size());
      most = std::max(most, page.rows.size());
      rows += page.rows.size();
    }
    const std::size_t per_page = rows_per_page(g);
    EXPECT_EQ(layout.pages.size(), (rows + per_page - 1) / per_page);
    EXPECT_LE(most - fewest, 1u);
    if (layout.pages.size() > 1) ++multi_page;
  }
  EXPECT_GT(multi_page, 10);
}

TEST(RealMotions, ALargerPageNeverGivesFewerPanels) {
  DYNCOMIC_REQUIRE_SHARED_DATA();
  for (const RealTree& real : real_trees()) {
    SCOPED_TRACE(real.name);
    std::vector<std::vector<int>> counts;
    for (double width = 200; width <= 1400; width += 100) {
      counts.emplace_back();
      for (double height = 200; height <= 1800; height += 100) {
        PageGeometry g;
        g.width = width;
        g.height = height;
        counts.back().push_back(panel_count(plan_pages(real.tree, g, {.mode = Mode::kFit})));
      }
    }
    for (std::size_t w = 0; w < counts.size(); ++w) {
      for (std::size_t h = 0; h < counts[w].size(); ++h) {
        if (w > 0) {
          EXPECT_GE(counts[w][h], counts[w - 1][h]) << "wider page " << 200 + 100 * w;
        }
        if (h > 0) {
          EXPECT_GE(counts[w][h], counts[w][h - 1]) << "taller page " << 200 + 100 * h;
        }
      }
    }
  }
}

TEST(RealMotions, TimebarsAreLocallyOptimalAndShorterBarsShowFewerPanels) {
  DYNCOMIC_REQUIRE_SHARED_DATA();
  constexpr double kPanelHeight = 60;
  int halvings = 0, fewer = 0, more = 0;
  for (const RealTree& real : real_trees()) {
    SCOPED_TRACE(real.name);
    const SnapshotTree& tree = real.tree;
    // From a bar twice as long as the comic of all leaves down to one panel's width.
    double leaves_length = 0;
    for (int i = 0; i < tree.leaf_count(); ++i)
      leaves_length += natural_panel_width(tree.nodes[i].aspect, kPanelHeight, 1e9);
    std::vector<int> counts;
    for (double bar = 2 * leaves_length; bar >= kPanelHeight * kMinPanelAspect; bar /= 2) {
      SCOPED_TRACE("bar " + std::to_string(bar));
      const TimebarComic comic = fit_timebar(tree, bar, kPanelHeight);
      std::string why;
      ASSERT_TRUE(testing::tiles_all_frames(tree, comic.cut, &why)) << why;
      for (const Cut& other : neighbours(tree, comic.cut))
        EXPECT_GE(timebar_mismatch(tree, other, bar, kPanelHeight), comic.mismatch - 1e-9);
      counts.push_back(comic.cut.panel_count());
    }
    // A bar no wider than the narrowest panel shows the root.
    EXPECT_EQ(fit_timebar(tree, kPanelHeight * kMinPanelAspect, kPanelHeight).cut.panel_count(), 1);
    for (std::size_t i = 1; i < counts.size(); ++i) {
      ++halvings;
      if (counts[i] < counts[i - 1]) ++fewer;
      if (counts[i] > counts[i - 1]) ++more;
    }
  }
  std::cout << "time bar halvings: " << halvings << ", fewer panels " << fewer << ", more " << more
            << "\n";
  // Eq. 10 does not promise fewer panels on every shorter bar (on random trees
  // about 0.5 % of halvings add one), but on real motions a halved bar
  // practically never shows more.
  EXPECT_GT(fewer, halvings / 3);
  EXPECT_LE(more, halvings / 100);
}

// The depth of `node` below the root.
int depth_of(const SnapshotTree& tree, int node) {
  int depth = 0;
  for (int up = tree.nodes[node].parent; up >= 0; up = tree.nodes[up].parent) ++depth;
  return depth;
}

TEST(RealMotions, APageOfOneRowGivesTheRootOrANearRootCut) {
  DYNCOMIC_REQUIRE_SHARED_DATA();
  std::map<int, int> panels_seen;
  int deepest = 0;
  for (const RealTree& real : real_trees()) {
    SCOPED_TRACE(real.name);
    PageGeometry g;
    g.height = g.margin_top + g.margin_bottom + g.panel_height + g.caption_height + 1;
    ASSERT_EQ(rows_per_page(g), 1);
    const PageLayout layout = plan_pages(real.tree, g, {.mode = Mode::kFit});
    expect_valid_layout(real.tree, layout);
    const std::vector<PanelPlacement> panels = panels_in_order(layout);
    ++panels_seen[static_cast<int>(panels.size())];
    // Near the root: a comic of the §6.1 sequence, no longer than what one row
    // holds at the narrowest panels (plus the one overshooting comic §6.3's
    // best fit may take, shrunk into the row).
    std::vector<int> nodes;
    for (const PanelPlacement& p : panels) nodes.push_back(p.node);
    EXPECT_EQ(cut_with_panels(real.tree, static_cast<int>(nodes.size())).nodes, nodes);
    const double narrowest = g.panel_height * kMinPanelAspect;
    EXPECT_LE(static_cast<int>(panels.size()),
              static_cast<int>((g.content_width() + g.gutter) / (narrowest + g.gutter)) + 1);
    for (const PanelPlacement& p : panels) deepest = std::max(deepest, depth_of(real.tree, p.node));
  }
  std::cout << "one-row pages, panels: ";
  for (const auto& [count, motions] : panels_seen)
    std::cout << count << " (" << motions << " motions) ";
  std::cout << "; deepest node " << deepest << "\n";
}

// The share of the frames in the largest panel of `cut`, and that panel.
std::pair<double, int> largest_panel(const SnapshotTree& tree, const Cut& cut) {
  int largest = cut.nodes.front();
  for (const int node : cut.nodes)
    if (tree.nodes[node].snapshot.range.size() > tree.nodes[largest].snapshot.range.size())
      largest = node;
  return {static_cast<double>(tree.nodes[largest].snapshot.range.size()) / tree.frame_count,
          largest};
}

TEST(RealMotions, ComicsOfKPanelsAreBalancedUnlessALeafIsLong) {
  DYNCOMIC_REQUIRE_SHARED_DATA();
  // The balance the length term keeps (docs/method.md): in the comic of k
  // panels (§6.1) the largest panel holds at most 3/k of the frames — unless
  // it is a leaf, which no comic divides: a still stretch is one leaf (§5.1),
  // and bandai's dance-short_normal_001 stands still for its first 9.5 s, 15 %
  // of the motion, its largest panel from 32 panels on.
  int comics = 0, long_leaves = 0;
  for (const RealTree& real : real_trees()) {
    SCOPED_TRACE(real.name);
    const SnapshotTree& tree = real.tree;
    EXPECT_LE(tree_depth(tree), 4 * std::log2(std::max(tree.leaf_count(), 2)));
    for (int k = 2; 2 * k <= tree.leaf_count(); k *= 2) {
      SCOPED_TRACE(k);
      const auto [share, node] = largest_panel(tree, cut_with_panels(tree, k));
      ++comics;
      if (share > 3.0 / k) {
        EXPECT_TRUE(tree.nodes[node].is_leaf()) << share * k << " times an even share";
        ++long_leaves;
      }
    }
  }
  EXPECT_GT(comics, 250);
  EXPECT_LE(long_leaves, 1);
}

// cmu-131's three clips end to end `repeats` times, each moved on the floor to
// start where the one before ended (so the path has no jumps): a long capture
// of real motion.
Poses repeated_cmu_131(int repeats) {
  std::vector<Poses> clips;
  for (const char* name : {"131_01.bvh", "131_02.bvh", "131_03.bvh"}) {
    clips.push_back(testing::load_poses(testing::shared_data_dir() / "cmu-131" / name));
  }
  Poses poses = clips.front();
  poses.positions.clear();
  poses.frame_count = 0;
  const int joints = poses.joint_count();
  Eigen::Vector3d end = Eigen::Vector3d::Zero();  // where the root stands at the last frame
  for (int r = 0; r < repeats; ++r) {
    for (const Poses& clip : clips) {
      Eigen::Vector3d shift = end - clip.at(0, 0);
      shift.y() = 0;
      if (poses.frame_count == 0) shift.setZero();
      for (int f = 0; f < clip.frame_count; ++f)
        for (int j = 0; j < joints; ++j) poses.positions.push_back(clip.at(f, j) + shift);
      poses.frame_count += clip.frame_count;
      end = poses.at(poses.frame_count - 1, 0);
    }
  }
  return poses;
}

TEST(RealMotions, ALongCaptureGivesAShallowTreeAndBalancedComics) {
  DYNCOMIC_REQUIRE_SHARED_DATA();
  // 3.7 minutes at 120 fps (26,744 frames, 360 leaves). With Eq. 5 and 8 as
  // printed its tree was a chain 34 deep whose comic of 64 panels had one panel
  // of 73 % of the frames; the 10-minute and 1-hour versions are measured by
  // bench/tree/long_motions.sh.
  const Poses poses = repeated_cmu_131(8);
  ASSERT_EQ(poses.frame_count, 8 * (994 + 1247 + 1102));
  const SnapshotTree tree = build_snapshot_tree(poses, analyze_body(poses));
  EXPECT_LE(tree_depth(tree), 4 * std::log2(tree.leaf_count()));
  for (int k = 2; k <= 64; k *= 2) {
    SCOPED_TRACE(k);
    EXPECT_LE(largest_panel(tree, cut_with_panels(tree, k)).first, 3.0 / k);
  }
  // The default comic is local: about the clips' own default comics end to end.
  int clips_default = 0;
  for (const RealTree& real : real_trees())
    if (real.name.starts_with("cmu-131/"))
      clips_default += cut_by_threshold(real.tree, kDefaultComplexityThreshold).panel_count();
  ASSERT_GT(clips_default, 3);
  const int panels = cut_by_threshold(tree, kDefaultComplexityThreshold).panel_count();
  EXPECT_GE(panels, 0.75 * 8 * clips_default);
  EXPECT_LE(panels, 1.25 * 8 * clips_default);
}

}  // namespace
}  // namespace dyncomic
