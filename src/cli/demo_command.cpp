// `dyncomic demo -o OUT`: the whole pipeline on the motion the project ships
// (examples/walk_and_wave.bvh): read, tree (§5), comic (§6.1, §6.3), pages.
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>

#include "cli/commands.h"
#include "cli/motion_input.h"
#include "cli/output.h"
#include "common/error.h"
#include "compose/page_planner.h"
#include "layout/resources.h"
#include "render/comic_renderer.h"
#include "tree/tree_builder.h"

namespace dyncomic::cli {
namespace {

// The shipped example (examples/procedural/shipped_examples.h).
constexpr const char* kDemoMotion = "examples/walk_and_wave.bvh";
constexpr const char* kDemoTitle = "dyncomic demo: walk and wave";

struct DemoOptions {
  std::string output;
  std::string layout = std::string(kDefaultLayout);
  std::string look = std::string(kDefaultTemplate);
  std::string title = kDemoTitle;
  std::string format;
  double dpi = 150;
};

void run(const DemoOptions& options) {
  const auto format = choose_output_format(options.output, options.format);
  if (!format) {
    throw UsageError(options.format.empty()
                         ? "-o " + options.output + ": the extension says no format (use .pdf, .svg or .png, or --format)"
                         : "--format " + options.format + ": expected pdf, svg or png");
  }
  if (options.dpi < kMinDpi || options.dpi > kMaxDpi) throw UsageError("--dpi: expected 10 to 2400");
  const Layout layout = load_layout(options.layout);
  const ComicTemplate look = load_template(options.look);
  const std::filesystem::path motion = find_data_file(kDemoMotion);
  if (motion.empty()) {
    throw InputError({kDemoMotion, 0, 0},
                     "the shipped example motion is missing (set DYNCOMIC_DATA_DIR to the source tree)");
  }
  MotionInput input;
  input.path = motion.string();
  const Poses poses = load_poses(input);
  const SnapshotTree tree = build_snapshot_tree(poses);
  const PageLayout plan = plan_pages(tree, layout.geometry, PlanRequest{});
  RenderOptions render;
  render.format = *format;
  render.dpi = options.dpi;
  render.timestamp = file_timestamp(input.path);
  write_output(options.output, render_comic(poses, tree, plan, layout, look, options.title, render));
  int panels = 0;
  for (const PageLayoutPage& page : plan.pages)
    for (const RowLayout& row : page.rows) panels += static_cast<int>(row.panels.size());
  std::cerr << "wrote " << (options.output == "-" ? "standard output" : options.output) << ": "
            << plan.pages.size() << " page" << (plan.pages.size() == 1 ? "" : "s") << ", " << panels
            << " panels of " << motion.filename().string() << " (" << poses.frame_count << " frames, "
            << tree.leaf_count() << " leaves in the snapshot tree)\n";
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
  command->add_option("-o,--output", options->output, "Output file: .pdf, .svg or .png ('-' for standard output)")
      ->required()
      ->type_name("OUT");
  command->add_option("--layout", options->layout,
                      "Pages: a shipped layout (a4-storyboard, letter-landscape, figure-strip, comic-book) or an XML file")
      ->type_name("NAME|FILE");
  command->add_option("--template", options->look, "Look: a shipped template (classic, paper, blueprint) or an XML file")
      ->type_name("NAME|FILE");
  command->add_option("--title", options->title, "The comic's title (default: 'dyncomic demo: walk and wave')");
  command->add_option("--format", options->format, "pdf, svg or png, when the output's extension does not say")
      ->type_name("FORMAT");
  command->add_option("--dpi", options->dpi, "Pixels per inch of PNG output (default 150)");
  command->callback([options] {
    try {
      run(*options);
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
  });
}

}  // namespace dyncomic::cli
