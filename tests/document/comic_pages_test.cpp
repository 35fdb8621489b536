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

namespace dyncomic {
namespace {

// Crop marks: on the trim lines' extensions, every one outside the bleed box
// and inside the media box; the trim and bleed boxes where the layout says.
TEST(ComicDocument, CropMarksLieOutsideTheBleedBox) {
  const testing::ExampleTree& e = testing::example_tree();
  Layout layout = load_layout("comic-book", testing::project_data_dirs());
  layout.crop_marks = true;
  const PageLayout plan = plan_pages(e.tree, layout.geometry, PlanRequest{});
  const ComicSection section{&e.poses, &e.body.body, &e.tree, &plan, ""};
  const ComicDocument document = make_comic_document(std::span(&section, 1), layout, "");
  const Rect trim = document.trim_box(), bleed = document.bleed_box();
  EXPECT_DOUBLE_EQ(trim.w, layout.geometry.width);
  EXPECT_DOUBLE_EQ(trim.h, layout.geometry.height);
  EXPECT_DOUBLE_EQ(bleed.x, trim.x - layout.bleed);
  EXPECT_DOUBLE_EQ(bleed.w, trim.w + 2 * layout.bleed);
  EXPECT_DOUBLE_EQ(document.width, bleed.w + 2 * kCropMarkSpace);
  ASSERT_EQ(document.crop_marks.size(), 8u);
  for (const ComicDocument::Line& mark : document.crop_marks) {
    for (const auto& [x, y] : {std::pair{mark.x0, mark.y0}, std::pair{mark.x1, mark.y1}}) {
      const bool inside_bleed =
          x > bleed.x && x < bleed.x + bleed.w && y > bleed.y && y < bleed.y + bleed.h;
      EXPECT_FALSE(inside_bleed) << x << ", " << y;
      EXPECT_GE(x, 0);
      EXPECT_LE(x, document.width);
      EXPECT_GE(y, 0);
      EXPECT_LE(y, document.height);
    }
    // On a trim line: vertical marks at its x, horizontal ones at its y.
    const bool vertical = mark.x0 == mark.x1;
    const double at = vertical ? mark.x0 : mark.y0;
    const bool on_trim = vertical ? (at == trim.x || at == trim.x + trim.w)
                                  : (at == trim.y || at == trim.y + trim.h);
    EXPECT_TRUE(on_trim);
    EXPECT_NEAR(std::abs(vertical ? mark.y1 - mark.y0 : mark.x1 - mark.x0), kCropMarkLength, 1e-9);
  }
  // Without crop marks: none, and the media box is the bleed box.
  layout.crop_marks = false;
  const ComicDocument plain = make_comic_document(std::span(&section, 1), layout, "");
  EXPECT_TRUE(plain.crop_marks.empty());
  EXPECT_DOUBLE_EQ(plain.bleed_box().w, plain.width);
}

// A panel's note: the cues overlapping its frames, under it and no other.
TEST(ComicDocument, NotesUnderTheirPanels) {
  const testing::ExampleTree& e = testing::example_tree();
  const Layout layout = load_layout("a4-storyboard", testing::project_data_dirs());
  const PageLayout plan =
      plan_pages(e.tree, layout.geometry, {.mode = PlanRequest::Mode::kPanels, .panels = 3});
  std::vector<PanelPlacement> panels;
  for (const RowLayout& row : plan.pages.at(0).rows)
    panels.insert(panels.end(), row.panels.begin(), row.panels.end());
  ASSERT_GE(panels.size(), 2u);
  const double t = (panels[1].frames.first + 2) * e.poses.frame_time;
  CueTrack notes{"n.vtt", {{"a", t, t + 0.01, "Only here", 3}}};
  const ComicSection section{&e.poses, &e.body.body, &e.tree, &plan, "", false, {}, &notes};
  const ComicDocument document = make_comic_document(std::span(&section, 1), layout, "");
  int shown = 0;
  for (const DocumentPage& page : document.pages)
    for (const PanelContent& panel : page.panels)
      if (panel.caption && panel.caption->text.find("Only here") != std::string::npos) {
        ++shown;
        EXPECT_TRUE(panel.caption->keep_whole);
        EXPECT_EQ(panel.caption->origin.name, "n.vtt");
        EXPECT_NE(panel.caption->text.find("#2"), std::string::npos) << panel.caption->text;
      }
  EXPECT_EQ(shown, 1);
}

}  // namespace
}  // namespace dyncomic
