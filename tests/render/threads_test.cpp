// The library from several threads at once: trees, documents and drawings
// of different motions made concurrently are the bytes of the serial run.
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "dyncomic/compose/page_planner.h"
#include "dyncomic/document/comic_pages.h"
#include "dyncomic/layout/resources.h"
#include "dyncomic/render/document_renderer.h"
#include "dyncomic/tree/tree_builder.h"
#include "dyncomic/tree/tree_json.h"

#include "procedural/procedural_motion.h"
#include "support/motion_files.h"
#include "support/shared_data.h"

namespace dyncomic {
namespace {

struct Job {
  Poses poses;
  std::string layout, look;
  OutputFormat format;
  std::string title;
};

struct Result {
  std::string tree, drawing;
};

// Everything from the poses on: tree, plan, document, drawing.
Result run(const Job& job) {
  const BodyAnalysis body = analyze_body(job.poses);
  const SnapshotTree tree = build_snapshot_tree(job.poses, body);
  const Layout layout = load_layout(job.layout, testing::project_data_dirs());
  const ComicTemplate look = load_template(job.look, testing::project_data_dirs());
  const PageLayout plan = plan_pages(tree, layout.geometry, PlanRequest{});
  const ComicSection section{&job.poses, &body.body, &tree, &plan, ""};
  RenderOptions options;
  options.format = job.format;
  options.dpi = 40;
  return {snapshot_tree_json(tree, job.poses),
          render_document(make_comic_document(std::span(&section, 1), layout, job.title), look,
                          options)};
}

std::vector<Job> jobs() {
  std::vector<Job> result;
  const char* layouts[] = {"a4-storyboard", "letter-landscape", "figure-strip", "comic-book"};
  const char* looks[] = {"classic", "paper", "blueprint"};
  const OutputFormat formats[] = {OutputFormat::kPdf, OutputFormat::kSvg, OutputFormat::kPng};
  std::vector<Poses> motions{testing::load_poses(testing::example_motion())};
  for (const auto path :
       {examples::WalkPath::kStraight, examples::WalkPath::kCircle, examples::WalkPath::kSpiral}) {
    examples::ProceduralMotionSpec spec;
    spec.path = path;
    spec.walk_seconds = 4;
    motions.push_back(testing::load_poses_from_text(examples::procedural_bvh(spec), "walk.bvh"));
  }
  for (const auto& file : testing::shared_bvh_files("cmu-131"))
    if (motions.size() < 7) motions.push_back(testing::load_poses(file));
  for (std::size_t i = 0; i < motions.size(); ++i) {
    // Japanese titles take their glyphs from a system font: the fallback
    // cache is filled from several threads too.
    result.push_back({motions[i], layouts[i % 4], looks[i % 3], formats[i % 3],
                      i % 2 ? "\xE6\xAD\xA9\xE3\x81\x8F " + std::to_string(i) : ""});
  }
  return result;
}

TEST(Threads, ConcurrentRunsGiveTheSerialBytes) {
  const std::vector<Job> work = jobs();
  ASSERT_GE(work.size(), 4u);
  std::vector<Result> serial;
  for (const Job& job : work) serial.push_back(run(job));
  // Every job twice, all at once.
  std::vector<Result> concurrent(2 * work.size());
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < concurrent.size(); ++i)
    threads.emplace_back([&, i] { concurrent[i] = run(work[i % work.size()]); });
  for (std::thread& thread : threads) thread.join();
  for (std::size_t i = 0; i < concurrent.size(); ++i) {
    SCOPED_TRACE("job " + std::to_string(i % work.size()));
    EXPECT_EQ(concurrent[i].tree, serial[i % work.size()].tree);
    EXPECT_EQ(concurrent[i].drawing, serial[i % work.size()].drawing);
    EXPECT_FALSE(concurrent[i].drawing.empty());
  }
}

// A catalog's workers: panels drawn as PDFs (no text) and read back by
// qpdf on several threads at once give the serial bytes. Run under
// ThreadSanitizer too (.ci/check-tsan).
TEST(Threads, PanelDrawingsAtOnceGiveTheSerialBytes) {
  const Layout layout = load_layout("a4-catalog", testing::project_data_dirs());
  std::vector<std::vector<PanelContent>> panel_sets;
  std::vector<ComicTemplate> looks;
  const char* names[] = {"classic", "paper", "blueprint"};
  const Poses poses = testing::load_poses(testing::example_motion());
  const BodyAnalysis body = analyze_body(poses);
  TreeOptions single;
  single.threads = 1;
  const SnapshotTree tree = build_snapshot_tree(poses, body, single);
  const PageLayout plan = plan_pages(tree, layout.geometry, PlanRequest{});
  const ComicSection section{&poses, &body.body, &tree, &plan, ""};
  const ComicDocument document = make_comic_document(std::span(&section, 1), layout, "");
  for (const DocumentPage& page : document.pages) {
    std::vector<PanelContent> panels = page.panels;
    for (PanelContent& panel : panels) panel.caption.reset();
    panel_sets.push_back(std::move(panels));
  }
  for (const char* name : names) looks.push_back(load_template(name, testing::project_data_dirs()));
  const Rect box{0, 0, document.width, document.height};
  const auto draw = [&](std::size_t i) {
    const std::string pdf = render_panels_pdf(panel_sets[i % panel_sets.size()], box,
                                              looks[i % looks.size()], "job " + std::to_string(i));
    return is_panels_pdf(pdf, box, "job " + std::to_string(i)) ? pdf : std::string();
  };
  const std::size_t count = 2 * std::max(panel_sets.size(), looks.size()) + 2;
  std::vector<std::string> serial, concurrent(count);
  for (std::size_t i = 0; i < count; ++i) serial.push_back(draw(i));
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < count; ++i) threads.emplace_back([&, i] { concurrent[i] = draw(i); });
  for (std::thread& thread : threads) thread.join();
  for (std::size_t i = 0; i < count; ++i) {
    SCOPED_TRACE("drawing " + std::to_string(i));
    EXPECT_FALSE(serial[i].empty());
    EXPECT_EQ(concurrent[i], serial[i]);
  }
}

}  // namespace
}  // namespace dyncomic
