#include "dyncomic/document/floor_map.h"

#include <gtest/gtest.h>

#include "dyncomic/compose/page_planner.h"
#include "dyncomic/document/comic_pages.h"
#include "dyncomic/layout/resources.h"
#include "dyncomic/tree/tree_builder.h"

#include "support/motion_files.h"
#include "support/shared_data.h"

namespace dyncomic {
namespace {

struct Comic {
  Poses poses;
  BodyAnalysis body;
  SnapshotTree tree;
  bool map = false;
  PageLayout plan;
  ComicDocument document;
};

// The default comic of `motion` on `layout` as the command makes it.
Comic comic_of(const std::filesystem::path& motion, const Layout& layout,
               FloorMapMode mode = FloorMapMode::kAuto) {
  Comic c;
  c.poses = testing::load_poses(motion);
  c.body = analyze_body(c.poses);
  c.tree = build_snapshot_tree(c.poses, c.body);
  c.map = shows_floor_map(mode, layout, c.poses, c.body.body, c.tree.nodes[c.tree.root].snapshot);
  c.plan = plan_pages(
      c.tree, c.map ? geometry_with_floor_map(layout.geometry, layout) : layout.geometry, {});
  const ComicSection section{&c.poses, &c.body.body, &c.tree, &c.plan, "", c.map};
  c.document = make_comic_document(std::span(&section, 1), layout, "");
  return c;
}

TEST(FloorMap, EveryPageOfEveryWalkLeftAndRightClipHasOneAMotionOnTheSpotNone) {
  DYNCOMIC_REQUIRE_SHARED_DATA();
  const Layout layout = load_layout("a4-storyboard", testing::project_data_dirs());
  int clips = 0;
  for (const auto& path : testing::shared_bvh_files("bandai-1")) {
    const std::string name = path.filename().string();
    if (name.find("_walk-left_") == std::string::npos &&
        name.find("_walk-right_") == std::string::npos)
      continue;
    SCOPED_TRACE(name);
    ++clips;
    const Comic c = comic_of(path, layout);
    ASSERT_TRUE(c.map);
    int panel = 0;
    for (const DocumentPage& page : c.document.pages) {
      ASSERT_TRUE(page.floor_map.has_value());
      const FloorMap& map = *page.floor_map;
      // In the header's place, above the rows, beside the header's text.
      EXPECT_DOUBLE_EQ(map.box.w, layout.floor_map.width);
      EXPECT_LE(page.header.area.x + page.header.area.w, map.box.x);
      for (const PanelContent& p : page.panels) EXPECT_GE(p.panel.y, map.box.y + map.box.h);
      // A stretch per panel, numbered as the panels; every point in the box.
      ASSERT_EQ(map.stretches.size(), page.panels.size());
      ASSERT_EQ(map.paths.size(), 1u);
      for (const FloorMap::Stretch& s : map.stretches) {
        ++panel;
        if (s.label) {
          EXPECT_EQ(s.label->text, std::to_string(panel));
        }
        for (const auto& p : s.points) {
          EXPECT_GE(p.x(), map.box.x);
          EXPECT_LE(p.x(), map.box.x + map.box.w);
          EXPECT_GE(p.y(), map.box.y);
          EXPECT_LE(p.y(), map.box.y + map.box.h);
        }
      }
      // The walk reads left to right on the map as in the panels.
      EXPECT_GT(map.paths[0].back().x(), map.paths[0].front().x());
    }
  }
  EXPECT_EQ(clips, 30);
  for (const char* still : {"dataset-1_bow_normal_001.bvh", "dataset-1_byebye_normal_001.bvh",
                            "dataset-1_kick_normal_001.bvh"}) {
    SCOPED_TRACE(still);
    const Comic c = comic_of(testing::shared_data_dir() / "bandai-1/data" / still, layout);
    EXPECT_FALSE(c.map);
    for (const DocumentPage& page : c.document.pages) EXPECT_FALSE(page.floor_map.has_value());
  }
}

TEST(FloorMap, OnAndOffOverrideAutoAndNeedAPlace) {
  DYNCOMIC_REQUIRE_SHARED_DATA();
  const Layout layout = load_layout("a4-storyboard", testing::project_data_dirs());
  const auto bow = testing::shared_data_dir() / "bandai-1/data/dataset-1_bow_normal_001.bvh";
  const auto walk = testing::shared_data_dir() / "bandai-1/data/dataset-1_walk_normal_001.bvh";
  EXPECT_TRUE(comic_of(bow, layout, FloorMapMode::kOn).document.pages[0].floor_map);
  EXPECT_FALSE(comic_of(walk, layout, FloorMapMode::kOff).document.pages[0].floor_map);
  // The figure strip has no place for one.
  const Layout strip = load_layout("figure-strip", testing::project_data_dirs());
  EXPECT_FALSE(comic_of(walk, strip).map);
  try {
    comic_of(walk, strip, FloorMapMode::kOn);
    FAIL() << "on without a place";
  } catch (const RequestError& e) {
    EXPECT_EQ(e.field(), "floor_map");
  }
}

}  // namespace
}  // namespace dyncomic
