#include "dyncomic/document/comic_pages.h"

#include <gtest/gtest.h>

#include "dyncomic/compose/page_planner.h"
#include "dyncomic/layout/resources.h"
#include "dyncomic/tree/tree_builder.h"

#include "support/example_tree.h"
#include "support/shared_data.h"

namespace dyncomic {
namespace {

// One outline entry per motion, one child per page when a motion takes
// several; every page of every motion in one document.
TEST(ComicDocument, OutlinePerMotion) {
  const testing::ExampleTree& e = testing::example_tree();
  const Layout layout = load_layout("letter-landscape", testing::project_data_dirs());
  const PageLayout many = plan_pages(e.tree, layout.geometry, testing::every_leaf(e.tree));
  const PageLayout few = plan_pages(e.tree, layout.geometry, PlanRequest{});
  ASSERT_GE(many.pages.size(), 2u);
  const std::vector<ComicSection> sections{{&e.poses, &e.body.body, &e.tree, &many, "all leaves"},
                                           {&e.poses, &e.body.body, &e.tree, &few, ""}};
  const ComicDocument document = make_comic_document(sections, layout, "Two comics");
  EXPECT_EQ(document.title, "Two comics");
  ASSERT_EQ(document.pages.size(), many.pages.size() + few.pages.size());
  ASSERT_EQ(document.outline.size(), 2 + many.pages.size());
  EXPECT_EQ(document.outline[0].label, "all leaves");
  EXPECT_EQ(document.outline[0].parent, -1);
  EXPECT_TRUE(document.outline[1].label.starts_with("page 1: frames 0"))
      << document.outline[1].label;
  EXPECT_EQ(document.outline[1].parent, 0);
  EXPECT_EQ(document.outline.back().label, "walk_and_wave");
  EXPECT_EQ(document.outline.back().page, static_cast<int>(many.pages.size()));
}

// Everything the renderer needs is in the document: the page size with its
// bleed, every panel's picture and caption box, headers and footers with
// their placeholders replaced, and where each text came from.
TEST(ComicDocument, PagesCarryTheirBandsAndCaptions) {
  const testing::ExampleTree& e = testing::example_tree();
  const Layout layout = load_layout("comic-book", testing::project_data_dirs());
  const PageLayout plan = plan_pages(e.tree, layout.geometry, testing::every_leaf(e.tree));
  const ComicSection section{&e.poses, &e.body.body, &e.tree, &plan, ""};
  const ComicDocument document = make_comic_document(std::span(&section, 1), layout, "");
  EXPECT_EQ(document.title, "walk_and_wave");  // the motion's name when none is given
  EXPECT_DOUBLE_EQ(document.width, layout.media_width());
  EXPECT_DOUBLE_EQ(document.height, layout.media_height());
  EXPECT_DOUBLE_EQ(document.bleed, layout.bleed);
  ASSERT_EQ(document.pages.size(), plan.pages.size());
  int panel_number = 0;
  for (std::size_t p = 0; p < document.pages.size(); ++p) {
    const DocumentPage& page = document.pages[p];
    // comic-book: {title} centred in the header, {page} in the footer.
    EXPECT_EQ(page.header.parts[1], "walk_and_wave");
    EXPECT_EQ(page.header.origins[1].kind, TextOrigin::Kind::kField);
    EXPECT_EQ(page.header.origins[1].name, "title");
    EXPECT_EQ(page.footer.parts[1], std::to_string(p + 1));
    EXPECT_EQ(page.footer.origins[1].name, layout.source);
    EXPECT_DOUBLE_EQ(page.header.area.h, layout.geometry.header_height);
    std::size_t planned = 0;
    for (const RowLayout& row : plan.pages[p].rows) planned += row.panels.size();
    ASSERT_EQ(page.panels.size(), planned);
    std::size_t k = 0;
    for (const RowLayout& row : plan.pages[p].rows) {
      for (const PanelPlacement& placement : row.panels) {
        const PanelContent& panel = page.panels[k++];
        ++panel_number;
        EXPECT_DOUBLE_EQ(panel.panel.x, placement.panel.x);
        ASSERT_FALSE(panel.scene.subjects.empty());
        EXPECT_FALSE(panel.scene.subjects[0].key_poses.empty());
        ASSERT_TRUE(panel.caption);
        EXPECT_DOUBLE_EQ(panel.caption->box.y, placement.caption.y + kCaptionGap);
        EXPECT_EQ(panel.caption->origin.name, e.poses.source);
        EXPECT_TRUE(panel.caption->text.starts_with(std::to_string(placement.frames.first)))
            << panel.caption->text;
      }
    }
  }
  EXPECT_EQ(panel_number, e.tree.leaf_count());
}

}  // namespace
}  // namespace dyncomic
