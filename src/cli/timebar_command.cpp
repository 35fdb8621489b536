// `dyncomic timebar MOTION -o OUT --width LEN`: the comic-guided time bar of
// §6.2 as a figure — the comic whose panels best match their share of the
// frames (Eq. 10, 11), side by side over a time axis, each joined to its frames.
#include <memory>
#include <string>

#include "dyncomic/cli/commands.h"
#include "dyncomic/cli/data_folders.h"
#include "dyncomic/cli/motion_input.h"
#include "dyncomic/cli/option_values.h"
#include "dyncomic/cli/output.h"
#include "dyncomic/cli/render_output.h"
#include "dyncomic/compose/page_planner.h"
#include "dyncomic/document/timebar_document.h"
#include "dyncomic/layout/resources.h"
#include "dyncomic/render/document_renderer.h"
#include "dyncomic/tree/tree_builder.h"

namespace dyncomic::cli {
namespace {

struct TimebarOptions {
  MotionInput input;
  std::string output;
  std::string width = "180mm";  // the figure's width (a two-column paper's text width)
  std::string height = "25mm";  // the panels' height
  RenderOutput render;
};

void run(const TimebarOptions& options) {
  const RenderOptions render = render_options(options.render, options.input.path);
  const double width = length_option("--width", options.width);
  const double height = length_option("--height", options.height);
  name_option_values({{"width", options.width}, {"panel_height", options.height}});
  // Everything the command line names is checked before the motion is read.
  const Layout figure = timebar_figure_layout(width, height, !options.render.title.empty());
  const ComicTemplate look = load_template(options.render.look, data_dirs());
  const std::string inputs[] = {options.input.path, look.source};
  check_output_path("-o", options.render.output, inputs);

  const Poses poses = load_poses(options.input);
  const BodyAnalysis body = analyze_body(poses);
  const SnapshotTree tree = build_snapshot_tree(poses, body, {.threads = options.input.jobs});
  // The figure's page is planned as `comic --timebar` plans a layout's (§6.2).
  PlanRequest request;
  request.mode = PlanRequest::Mode::kTimebar;
  request.timebar_width = timebar_figure_bar(width);
  const PageLayout plan = plan_pages(tree, figure.geometry, request);
  const ComicSection section{&poses, &body.body, &tree, &plan, ""};
  const ComicDocument document =
      make_timebar_document(section, figure, options.render.title, /*title_line=*/true);
  write_output(options.render.output, render_document(document, look, render));
  const std::size_t panels = document.pages.front().panels.size();
  report_written(options.render.output, std::to_string(panels) + " panel" +
                                            (panels == 1 ? "" : "s") + " over " +
                                            std::to_string(poses.frame_count) + " frames");
}

}  // namespace

void add_timebar_command(CLI::App& app) {
  auto options = std::make_shared<TimebarOptions>();
  auto* command = app.add_subcommand(
      "timebar", "Draw the comic-guided time bar of a motion (§6.2) as a PDF, SVG or PNG figure");
  command->description(
      "Chooses, from the snapshot tree, the comic whose panels' shares of the bar best match\n"
      "their shares of the frames (Choi et al. 2013, §6.2, Eq. 10 and 11) and draws it: the\n"
      "panels side by side over a time axis, each joined to the stretch of frames it shows,\n"
      "with ticks at panel boundaries (above) and at round times (below). A long trajectory\n"
      "over a short stretch of the axis is a fast motion.");
  add_motion_input(*command, options->input);
  add_jobs_option(*command, options->input.jobs);
  command
      ->add_option("--width", options->width,
                   "Width of the whole figure, with a unit (default 180mm)")
      ->type_name("LEN");
  command
      ->add_option("--height", options->height, "Height of the panels, with a unit (default 25mm)")
      ->type_name("LEN");
  add_render_output(*command, options->render, /*output_required=*/true, "none");
  command->callback([options] { run(*options); });
}

}  // namespace dyncomic::cli
