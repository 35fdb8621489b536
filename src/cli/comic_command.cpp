// `dyncomic comic MOTION`: a full-frame comic laid out on pages (§5.3, §6).
//
// The command reads the motion, builds its snapshot tree, plans the pages in
// the chosen mode and writes what was asked for: the plan as JSON (--plan).
// Drawing the pages (-o OUT, the publishing stage) joins as a second output
// of the same plan in run_comic().
#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "cli/commands.h"
#include "cli/motion_input.h"
#include "cli/output.h"
#include "compose/length.h"
#include "compose/page_planner.h"
#include "tree/tree_builder.h"

namespace dyncomic::cli {
namespace {

struct ComicOptions {
  MotionInput input;
  std::string plan_path;            // --plan: "" = none, "-" = standard output
  std::optional<int> panels;        // --panels N
  std::optional<double> threshold;  // --threshold T
  bool fit = false;                 // --fit
  std::string timebar;              // --timebar WIDTH (a length), "" = none
  std::string page;                 // --page WxH or a name, "" = the default page
};

constexpr const char* kFooter =
    "Modes (at most one; without one, the default comic collapses every node of the\n"
    "snapshot tree less complex than 0.5, §6.1):\n"
    "  --panels N     exactly N panels, 1 to the number of leaves of the tree (§6.1)\n"
    "  --threshold T  collapse every node whose combining complexity is below T (§6.1)\n"
    "  --fit          the comic that best fills one page (§6.3)\n"
    "  --timebar W    a comic-guided time bar W long: one row, panels over their frames (§6.2)\n"
    "Comics longer than a page continue over as many pages as they need, rows spread\n"
    "evenly. Lengths take a unit: mm, cm, in, pt (1/72 in) or px (1/96 in), as in 297mm,\n"
    "11in, 612pt. Page sizes: WIDTHxHEIGHT (210mmx297mm) or a name: A3, A4, A5, A6, B4,\n"
    "B5, Letter, Legal, Tabloid, Comic, optionally with -landscape (A4-landscape).\n"
    "Pages have 0.5 in margins, panels 110 pt high over a 14 pt caption band, 8 pt between\n"
    "panels and 10 pt between rows. The plan (schema in docs/composition.md) gives every\n"
    "rectangle in points from the page's top-left corner; frames count from 0 at the first\n"
    "frame read (with --frames A:B, frame A of the file).";

// The page to plan on. Without --page the default page (A4 portrait, 0.5 in
// margins); a time bar without --page gets a strip page just big enough for it.
PageGeometry page_geometry(const ComicOptions& options, std::optional<double> timebar_width) {
  PageGeometry geometry;
  if (!options.page.empty()) {
    try {
      const PageSize size = parse_page_size(options.page, {"--page", 0, 0});
      geometry.width = size.width;
      geometry.height = size.height;
    } catch (const InputError& e) {
      throw UsageError(e.what());
    }
  } else if (timebar_width) {
    geometry.width = *timebar_width + geometry.margin_left + geometry.margin_right;
    geometry.height = geometry.margin_top + geometry.header_height + geometry.panel_height +
                      geometry.caption_height + geometry.footer_height + geometry.margin_bottom;
  }
  if (const std::string problem = page_geometry_problem(geometry); !problem.empty()) {
    const std::string page = !options.page.empty() ? "--page " + options.page
                             : timebar_width ? "the strip page of --timebar " + options.timebar
                                             : "the default page";
    throw UsageError(page + ": " + problem);
  }
  return geometry;
}

// Everything about the command line that can be checked before reading the motion.
struct CheckedOptions {
  PlanRequest request;
  PageGeometry geometry;
};

CheckedOptions check_options(const ComicOptions& options) {
  if (options.plan_path.empty())
    throw UsageError(
        "nothing to write: give --plan FILE ('-' for standard output); drawing "
        "pages with -o comes with the publishing stage");
  CheckedOptions checked;
  std::optional<double> timebar_width;
  if (!options.timebar.empty()) {
    try {
      timebar_width = parse_length_or_throw(options.timebar, {"--timebar", 0, 0});
    } catch (const InputError& e) {
      throw UsageError(e.what());
    }
    if (!(*timebar_width > 0)) throw UsageError("--timebar: the bar must be longer than 0");
  }
  using Mode = PlanRequest::Mode;
  if (options.panels) {
    if (*options.panels < 1) throw UsageError("--panels must be 1 or more");
    checked.request = {.mode = Mode::kPanels, .panels = *options.panels};
  } else if (options.threshold) {
    if (!std::isfinite(*options.threshold)) throw UsageError("--threshold must be a finite number");
    checked.request = {.mode = Mode::kThreshold, .threshold = *options.threshold};
  } else if (options.fit) {
    checked.request = {.mode = Mode::kFit};
  } else if (timebar_width) {
    checked.request = {.mode = Mode::kTimebar, .timebar_width = *timebar_width};
  }
  checked.geometry = page_geometry(options, timebar_width);
  if (timebar_width && *timebar_width > checked.geometry.content_width() * (1 + 1e-12)) {
    throw UsageError("--timebar " + options.timebar +
                     " is longer than the page is wide inside its "
                     "margins; give a wider --page or leave --page out for a strip page");
  }
  return checked;
}

void run_comic(const ComicOptions& options) {
  const CheckedOptions checked = check_options(options);
  const Poses poses = load_poses(options.input);
  const SnapshotTree tree = build_snapshot_tree(poses);
  if (checked.request.mode == PlanRequest::Mode::kPanels &&
      checked.request.panels > tree.leaf_count()) {
    throw UsageError("--panels " + std::to_string(checked.request.panels) +
                     ": the snapshot tree of " + options.input.path + " has " +
                     std::to_string(tree.leaf_count()) + " leaves, so 1 to " +
                     std::to_string(tree.leaf_count()) + " panels");
  }
  PageLayout layout;
  try {
    layout = plan_pages(tree, checked.geometry, checked.request);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  if (!options.plan_path.empty()) write_output(options.plan_path, page_layout_json(layout));
  // The drawn pages (-o OUT) come here, from the same layout, tree and poses.
}

}  // namespace

void add_comic_command(CLI::App& app) {
  auto options = std::make_shared<ComicOptions>();
  auto* command = app.add_subcommand(
      "comic", "Lay out a full-frame comic of a motion on pages (plan as JSON with --plan)");
  add_motion_input(*command, options->input);
  command
      ->add_option("--plan", options->plan_path,
                   "Write the page plan as JSON to FILE ('-': standard output): pages, rows "
                   "and panel rectangles in points")
      ->type_name("FILE");
  auto* panels = command
                     ->add_option("--panels", options->panels,
                                  "Exactly N panels (1 to the tree's leaf count), by "
                                  "combining complexity (§6.1)")
                     ->type_name("N");
  auto* threshold = command
                        ->add_option("--threshold", options->threshold,
                                     "Collapse every tree node whose combining complexity "
                                     "is below T (§6.1)")
                        ->type_name("T");
  auto* fit = command->add_flag("--fit", options->fit,
                                "The comic that best fills one page: rows that fit × page "
                                "width (§6.3)");
  auto* timebar = command
                      ->add_option("--timebar", options->timebar,
                                   "A comic-guided time bar WIDTH long (a length: 180mm): one "
                                   "row whose panels sit over their frames (§6.2)")
                      ->type_name("WIDTH");
  command
      ->add_option("--page", options->page,
                   "Page size WIDTHxHEIGHT with units (210mmx297mm) or a name (A4, Letter, "
                   "A4-landscape, ...); default A4, or a strip just big enough for --timebar")
      ->type_name("WxH");
  panels->excludes(threshold)->excludes(fit)->excludes(timebar);
  threshold->excludes(fit)->excludes(timebar);
  fit->excludes(timebar);
  command->footer(kFooter);
  command->callback([options] { run_comic(*options); });
}

}  // namespace dyncomic::cli
