// `dyncomic explore MOTION -o PAGE.html`: the motion's dynamic comic as one
// self-contained HTML page (docs/explorer.md).
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dyncomic/cli/commands.h"
#include "dyncomic/cli/data_folders.h"
#include "dyncomic/cli/motion_input.h"
#include "dyncomic/cli/number_text.h"
#include "dyncomic/cli/output.h"
#include "dyncomic/cli/render_output.h"
#include "dyncomic/compose/complexity_cuts.h"
#include "dyncomic/compose/page_planner.h"
#include "dyncomic/document/captions.h"
#include "dyncomic/explore/explorer_page.h"
#include "dyncomic/layout/resources.h"
#include "dyncomic/tree/tree_builder.h"

namespace dyncomic::cli {
namespace {

struct ExploreOptions {
  MotionInput input;
  std::string output;
  std::string look = std::string(kDefaultTemplate);  // --template
  std::string title;                                 // --title; "" = the motion's name
  std::optional<int> panels;                         // --panels N: the first view
  std::optional<double> threshold;                   // --threshold T: the first view
};

// `text` as one word of a POSIX shell: as it is where it holds only
// characters no shell reads specially, else in single quotes.
std::string shell_word(const std::string& text) {
  const bool plain = !text.empty() && text.find_first_not_of(
                                          "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                          "0123456789-_./:=+,@%") == std::string::npos;
  if (plain) return text;
  std::string quoted = "'";
  for (const char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

// The `dyncomic comic` command that builds the same tree and draws in the
// same look: the motion and every option that changes what is read.
std::string print_command(const ExploreOptions& options) {
  const MotionInput& in = options.input;
  std::string command = "dyncomic comic " + shell_word(in.path);
  const auto add = [&](const std::string& option, const std::string& value) {
    if (!value.empty()) command += " " + option + " " + shell_word(value);
  };
  add("--input-format", in.format);
  if (in.fps > 0) add("--fps", number_text("%.17g", in.fps));
  add("--animation", in.animation);
  add("--skeleton", in.skeleton);
  add("--array", in.array);
  add("--up", in.up);
  add("--frames", in.frames);
  if (options.look != kDefaultTemplate) add("--template", options.look);
  if (!options.title.empty()) add("--title", options.title);
  return command;
}

void run_explore(const ExploreOptions& options) {
  name_option_values({{"title", options.title}});
  const ComicTemplate look = load_template(options.look, data_dirs());
  const std::string inputs[] = {options.input.path, look.source};
  check_output_path("-o", options.output, inputs);
  PlanRequest first;
  if (options.panels) first = {.mode = PlanRequest::Mode::kPanels, .panels = *options.panels};
  if (options.threshold)
    first = {.mode = PlanRequest::Mode::kThreshold, .threshold = *options.threshold};
  if (first.mode == PlanRequest::Mode::kPanels && first.panels < 1)
    throw RequestError("panels", std::to_string(first.panels), "a comic has 1 panel or more");

  const Poses poses = load_poses(options.input);
  const BodyAnalysis body = analyze_body(poses);
  const SnapshotTree tree = build_snapshot_tree(poses, body, {.threads = options.input.jobs});
  ExplorerRequest request;
  request.title = options.title.empty() ? motion_name(poses) : options.title;
  request.print_command = print_command(options);
  const std::string stem = std::filesystem::path(options.output).stem().string();
  request.output_name = options.output == "-" || stem.empty() ? "comic" : stem;
  request.first_view = first.mode == PlanRequest::Mode::kPanels
                           ? cut_with_panels(tree, first.panels)
                           : cut_by_threshold(tree, first.mode == PlanRequest::Mode::kThreshold
                                                        ? first.threshold
                                                        : kDefaultComplexityThreshold);
  write_output(options.output, explorer_html(tree, poses, body.body, look, request));
  report_written(options.output, std::to_string(tree.leaf_count()) + " leaves, first view " +
                                     std::to_string(request.first_view.panel_count()) + " panels");
}

}  // namespace

void add_explore_command(CLI::App& app) {
  auto options = std::make_shared<ExploreOptions>();
  auto* command = app.add_subcommand(
      "explore", "Write the dynamic comic of a motion as one interactive HTML page (-o)");
  command->description(
      "Writes one self-contained HTML file (no network, no external script, style or font;\n"
      "it opens from disk) that holds the motion's snapshot tree and draws it as SVG in the\n"
      "template's look: lengthen and shorten the comic by combining complexity (§6.1) with\n"
      "the slider, the drag handle or +/-; click a panel to expand it into its two children;\n"
      "browse it over a time bar with a playhead (§6.2) and play the figure; resize the\n"
      "window and the rows are wrapped again (§6.3). The page shows the `dyncomic comic\n"
      "--cut` command that prints what is on screen and saves it as a plan file\n"
      "(docs/explorer.md).");
  add_motion_input(*command, options->input);
  add_jobs_option(*command, options->input.jobs);
  command
      ->add_option("-o,--output", options->output, "The HTML file to write ('-': standard output)")
      ->required()
      ->type_name("FILE");
  command
      ->add_option("--template", options->look,
                   "The look: a shipped template (classic, paper, blueprint) or an XML file")
      ->type_name("NAME|FILE");
  command->add_option("--title", options->title, "The page's title (default: the motion's name)")
      ->type_name("TEXT");
  auto* panels =
      command->add_option("--panels", options->panels, "The first view: exactly N panels (§6.1)")
          ->type_name("N");
  auto* threshold =
      command
          ->add_option("--threshold", options->threshold,
                       "The first view: collapse every node less complex than T (§6.1); "
                       "without either, the default comic")
          ->type_name("T");
  panels->excludes(threshold);
  command->callback([options] { run_explore(*options); });
}

}  // namespace dyncomic::cli
