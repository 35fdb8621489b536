// `dyncomic demo -o OUT`: the whole pipeline on the motion the project ships
// (examples/walk_and_wave.bvh): read, tree (§5), comic (§6.1, §6.3), pages.
#include <iostream>
#include <memory>
#include <string>

#include "dyncomic/cli/commands.h"
#include "dyncomic/cli/data_folders.h"
#include "dyncomic/cli/motion_input.h"
#include "dyncomic/cli/output.h"
#include "dyncomic/cli/render_output.h"
#include "dyncomic/common/error.h"
#include "dyncomic/compose/page_planner.h"
#include "dyncomic/document/comic_pages.h"
#include "dyncomic/document/floor_map.h"
#include "dyncomic/layout/resources.h"
#include "dyncomic/render/document_renderer.h"
#include "dyncomic/tree/tree_builder.h"

namespace dyncomic::cli {
namespace {

// The shipped example (examples/procedural/shipped_examples.h).
constexpr const char* kDemoMotion = "examples/walk_and_wave.bvh";
constexpr const char* kDemoTitle = "dyncomic demo: walk and wave";

struct DemoOptions {
  std::string layout = std::string(kDefaultLayout);
  RenderOutput render;
};

void run(const DemoOptions& options) {
  const std::filesystem::path motion = find_data_file(data_dirs(), kDemoMotion);
  if (motion.empty()) {
    std::string searched;
    for (const auto& dir : data_dirs()) searched += (searched.empty() ? "" : ", ") + dir.string();
    throw InputError({kDemoMotion, 0, 0},
                     "the shipped example motion is in none of the data folders (searched: " +
                         (searched.empty() ? std::string("none") : searched) +
                         "); install dyncomic, or set DYNCOMIC_DATA_DIR to a folder holding "
                         "layouts/, templates/, fonts/ and examples/");
  }
  const RenderOptions render = render_options(options.render, motion.string());
  const Layout layout = load_layout(options.layout, data_dirs());
  const ComicTemplate look = load_template(options.render.look, data_dirs());
  const std::string inputs[] = {motion.string(), layout.source, look.source};
  check_output_path("-o", options.render.output, inputs);
  MotionInput input;
  input.path = motion.string();
  const Poses poses = load_poses(input);
  const BodyAnalysis body = analyze_body(poses);
  // Pages that read right to left show travel right to left (manga).
  const SnapshotTree tree =
      build_snapshot_tree(poses, body, {.right_to_left = layout.geometry.right_to_left});
  // The demo walks a curve: a floor map where the layout has a place for one.
  const bool floor_map = shows_floor_map(FloorMapMode::kAuto, layout, poses, body.body,
                                         tree.nodes[tree.root].snapshot);
  const PageLayout plan = plan_pages(
      tree, floor_map ? geometry_with_floor_map(layout.geometry, layout) : layout.geometry,
      PlanRequest{});
  const std::string title = options.render.title.empty() ? kDemoTitle : options.render.title;
  const ComicSection section{&poses, &body.body, &tree, &plan, "", floor_map};
  write_output(
      options.render.output,
      render_document(make_comic_document(std::span(&section, 1), layout, title), look, render));
  report_written(options.render.output, describe_plan(plan) + " of " + motion.filename().string() +
                                            " (" + std::to_string(poses.frame_count) + " frames, " +
                                            std::to_string(tree.leaf_count()) +
                                            " leaves in the snapshot tree)");
}

}  // namespace

void add_demo_command(CLI::App& app) {
  auto options = std::make_shared<DemoOptions>();
  auto* command = app.add_subcommand(
      "demo", "Render the shipped example motion end to end: a comic as PDF, SVG or PNG");
  command->description(
      "Reads examples/walk_and_wave.bvh (a procedural figure that walks a curve, then waves and\n"
      "hops), builds its snapshot tree, takes the default comic (§6.1) and lays it out on the\n"
      "layout's pages (§6.3): what 'dyncomic comic' does with any motion.");
  command
      ->add_option("--layout", options->layout,
                   "Pages: a shipped layout (a4-storyboard, letter-landscape, figure-strip, "
                   "comic-book, manga) or an XML file")
      ->type_name("NAME|FILE");
  add_render_output(*command, options->render, /*output_required=*/true,
                    std::string("'") + kDemoTitle + "'");
  command->callback([options] { run(*options); });
}

}  // namespace dyncomic::cli
