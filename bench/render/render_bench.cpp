// The publishing path of a long real motion, stage by stage (the target: the
// a4-storyboard PDF of a 10-minute 120 fps motion, tree included, in 30 s).
//
// usage: render_bench MOTION.bvh [benchmark flags]
// (bench_comic.sh makes the 10-minute motion from cmu-131 and runs this.)
// Reading the motion happens once, before timing; each benchmark then times
// what it names, from the poses on.
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "dyncomic/compose/page_planner.h"
#include "dyncomic/document/comic_pages.h"
#include "dyncomic/layout/resources.h"
#include "dyncomic/motion/load.h"
#include "dyncomic/render/document_renderer.h"
#include "dyncomic/tree/tree_builder.h"

namespace dyncomic {
namespace {

struct Input {
  Poses poses;
  BodyAnalysis body;
  SnapshotTree tree;
  Layout layout;
  ComicTemplate look;
};

std::unique_ptr<Input>& input() {
  static std::unique_ptr<Input> value;
  return value;
}

int panel_count(const PageLayout& plan) {
  int panels = 0;
  for (const PageLayoutPage& page : plan.pages)
    for (const RowLayout& row : page.rows) panels += static_cast<int>(row.panels.size());
  return panels;
}

PlanRequest request_for(int mode) {
  PlanRequest request;
  if (mode == 1) {  // every leaf a panel: the longest comic, the most pages
    request.mode = PlanRequest::Mode::kPanels;
    request.panels = input()->tree.leaf_count();
  }
  return request;
}

void report(benchmark::State& state, const PageLayout& plan, std::size_t bytes) {
  state.counters["frames"] = input()->poses.frame_count;
  state.counters["pages"] = static_cast<double>(plan.pages.size());
  state.counters["panels"] = panel_count(plan);
  state.counters["pdf_MB"] = static_cast<double>(bytes) / 1e6;
}

// Tree, plan and PDF from the poses: what `dyncomic comic MOTION -o OUT.pdf`
// does after reading. Arg 0: the default comic; 1: every leaf a panel.
void BM_TreePlanPdf(benchmark::State& state) {
  const Input& in = *input();
  for (auto _ : state) {
    const BodyAnalysis body = analyze_body(in.poses);
    const SnapshotTree tree = build_snapshot_tree(in.poses, body);
    const PageLayout plan =
        plan_pages(tree, in.layout.geometry, request_for(static_cast<int>(state.range(0))));
    const ComicSection section{&in.poses, &body.body, &tree, &plan, ""};
    const std::string pdf = render_document(
        make_comic_document(std::span(&section, 1), in.layout, ""), in.look, RenderOptions{});
    benchmark::DoNotOptimize(pdf.data());
    report(state, plan, pdf.size());
  }
}
BENCHMARK(BM_TreePlanPdf)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(1);

// The PDF alone, from a built tree and plan.
void BM_RenderPdf(benchmark::State& state) {
  const Input& in = *input();
  const PageLayout plan =
      plan_pages(in.tree, in.layout.geometry, request_for(static_cast<int>(state.range(0))));
  std::size_t bytes = 0;
  for (auto _ : state) {
    const ComicSection section{&in.poses, &in.body.body, &in.tree, &plan, ""};
    const std::string pdf = render_document(
        make_comic_document(std::span(&section, 1), in.layout, ""), in.look, RenderOptions{});
    bytes = pdf.size();
    benchmark::DoNotOptimize(pdf.data());
  }
  report(state, plan, bytes);
}
BENCHMARK(BM_RenderPdf)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace
}  // namespace dyncomic

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s MOTION.bvh [benchmark flags]\n", argv[0]);
    return 2;
  }
  using namespace dyncomic;
  auto in = std::make_unique<Input>();
  in->poses = load_motion(argv[1]).poses;
  in->body = analyze_body(in->poses);
  in->tree = build_snapshot_tree(in->poses, in->body);
  const DataDirs dirs{DYNCOMIC_SOURCE_DIR};
  in->layout = load_layout("a4-storyboard", dirs);
  in->look = load_template("classic", dirs);
  input() = std::move(in);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
