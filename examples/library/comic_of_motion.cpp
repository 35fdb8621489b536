// comic_of_motion MOTION OUT.pdf: the default comic of a motion on A4
// storyboard pages, through the library's one way in (motion/load.h) and
// its stages, in the order the data flows (docs/architecture.md).
#include <cstdio>
#include <dyncomic/common/error.h>
#include <dyncomic/compose/page_planner.h>
#include <dyncomic/document/comic_pages.h>
#include <dyncomic/layout/resources.h>
#include <dyncomic/motion/load.h>
#include <dyncomic/render/document_renderer.h>
#include <dyncomic/snapshot/body_analysis.h>
#include <dyncomic/tree/tree_builder.h>
#include <fstream>
#include <span>
#include <string>

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s MOTION OUT.pdf\n", argv[0]);
    return 2;
  }
  using namespace dyncomic;
  try {
    const DataDirs data{DYNCOMIC_DATA};
    const LoadedMotion motion = load_motion(argv[1]);
    const BodyAnalysis body = analyze_body(motion.poses);  // once, for the tree and the drawing
    const SnapshotTree tree = build_snapshot_tree(motion.poses, body);
    const Layout layout = load_layout("a4-storyboard", data);
    const PageLayout plan = plan_pages(tree, layout.geometry, PlanRequest{});
    const ComicSection section{&motion.poses, &body.body, &tree, &plan, ""};
    const ComicDocument document = make_comic_document(std::span(&section, 1), layout, "");
    RenderOptions options;  // PDF, dated 1970: the same bytes every run
    const std::string pdf = render_document(document, load_template("classic", data), options);
    std::ofstream(argv[2], std::ios::binary) << pdf;
    std::printf("%s: %d leaves, %zu page(s)\n", argv[2], tree.leaf_count(), document.pages.size());
    return 0;
  } catch (const InputError& e) {  // bad input: file:line:col: message
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  } catch (const RequestError& e) {  // a parameter out of range, by its field
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
}
