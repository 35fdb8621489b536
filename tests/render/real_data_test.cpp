// Publishing (docs/publishing.md) on real motion capture: every motion of
// ../shared/data/cmu-* and a sample of bandai-1, with every shipped layout ×
// template, read back as a user's tools would.
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "dyncomic/compose/page_planner.h"
#include "dyncomic/document/captions.h"
#include "dyncomic/document/comic_pages.h"
#include "dyncomic/layout/resources.h"
#include "dyncomic/render/document_renderer.h"
#include "dyncomic/tree/tree_builder.h"

#include "support/motion_files.h"
#include "support/pdf_inspect.h"
#include "support/shared_data.h"

namespace dyncomic {
namespace {

namespace fs = std::filesystem;

// Every 29th of the 174 bandai-1 files: six, spread over the contents
// (bow, bye, dance, ..., walk) and styles.
constexpr std::size_t kBandaiStride = 29;

std::vector<fs::path> motions() {
  std::vector<fs::path> files = testing::shared_bvh_files("cmu-131");
  for (const fs::path& f : testing::shared_bvh_files("cmu-cc")) files.push_back(f);
  const std::vector<fs::path> bandai = testing::shared_bvh_files("bandai-1");
  for (std::size_t i = 0; i < bandai.size(); i += kBandaiStride) files.push_back(bandai[i]);
  return files;
}

using testing::rgb;
using testing::squeeze;

TEST(RealData, EveryMotionEveryLayoutEveryTemplate) {
  DYNCOMIC_REQUIRE_SHARED_DATA();
  const bool tools = testing::expect_tool("qpdf") && testing::expect_tool("pdffonts");
  const std::vector<fs::path> files = motions();
  ASSERT_GE(files.size(), 14u);
  int documents = 0;
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.filename().string());
    const Poses poses = testing::load_poses(file);
    const BodyAnalysis body = analyze_body(poses);
    const SnapshotTree tree = build_snapshot_tree(poses, body);
    for (const std::string& layout_name : shipped_names(testing::project_data_dirs(), "layouts")) {
      const Layout layout = load_layout(layout_name, testing::project_data_dirs());
      const PageLayout plan = plan_pages(tree, layout.geometry, PlanRequest{});
      for (const std::string& template_name :
           shipped_names(testing::project_data_dirs(), "templates")) {
        SCOPED_TRACE(layout_name + " x " + template_name);
        const ComicTemplate look = load_template(template_name, testing::project_data_dirs());
        RenderOptions options;
        const ComicSection section{&poses, &body.body, &tree, &plan, ""};
        const std::string pdf =
            render_document(make_comic_document(std::span(&section, 1), layout, ""), look, options);
        ++documents;
        if (tools) {
          const std::string path = testing::write_temp_file(pdf, ".pdf");
          const testing::ToolResult check = testing::run_tool("qpdf --check '" + path + "'");
          EXPECT_EQ(check.exit_code, 0) << check.output;
          for (const testing::PdfFont& font : testing::pdf_fonts(path)) {
            EXPECT_TRUE(font.embedded) << font.name;
            EXPECT_EQ(font.type.find("Type 3"), std::string::npos)
                << font.name << ": " << font.type;
          }
          fs::remove(path);
        }
        const testing::PdfInfo info = testing::read_pdf(pdf);
        ASSERT_EQ(info.pages.size(), plan.pages.size());
        const testing::PdfRaster raster(pdf, 36);
        int panel_number = 0;
        for (std::size_t p = 0; p < plan.pages.size(); ++p) {
          EXPECT_NEAR(info.pages[p].width, layout.media_width(), 0.01);
          EXPECT_NEAR(info.pages[p].height, layout.media_height(), 0.01);
          const std::string text = squeeze(info.pages[p].text);
          for (const RowLayout& row : plan.pages[p].rows) {
            for (const PanelPlacement& panel : row.panels) {
              const std::string caption =
                  caption_text(layout.caption, poses, panel.frames, ++panel_number);
              EXPECT_NE(text.find(squeeze(caption)), std::string::npos) << caption;
              // Ink inside the panel, away from its frame: the picture is drawn.
              const Rect inner{panel.panel.x + layout.bleed + 5, panel.panel.y + layout.bleed + 5,
                               panel.panel.w - 10, panel.panel.h - 10};
              EXPECT_GT(raster.ink(static_cast<int>(p), inner, rgb(look.panel.fill)), 0.005)
                  << "panel " << panel_number << " (frames " << panel.frames.first << "-"
                  << panel.frames.last << ")";
            }
          }
        }
      }
    }
  }
  std::cerr << documents << " PDFs checked\n";
}

}  // namespace
}  // namespace dyncomic
