// `dyncomic comic MOTION`: a full-frame comic laid out on pages (§5.3, §6).
//
// The command reads the motion, builds its snapshot tree, plans the pages of
// the layout in the chosen mode and writes what was asked for: the drawn
// pages (-o OUT: PDF, SVG or PNG) and/or the plan as JSON (--plan), both of
// the same plan.
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "dyncomic/cli/commands.h"
#include "dyncomic/cli/data_folders.h"
#include "dyncomic/cli/motion_input.h"
#include "dyncomic/cli/option_values.h"
#include "dyncomic/cli/output.h"
#include "dyncomic/cli/render_output.h"
#include "dyncomic/compose/cut_selection.h"
#include "dyncomic/compose/page_planner.h"
#include "dyncomic/document/captions.h"
#include "dyncomic/document/comic_pages.h"
#include "dyncomic/document/floor_map.h"
#include "dyncomic/document/timebar_document.h"
#include "dyncomic/document/timecode.h"
#include "dyncomic/layout/resources.h"
#include "dyncomic/notes/cues.h"
#include "dyncomic/render/document_renderer.h"
#include "dyncomic/tree/tree_builder.h"

namespace dyncomic::cli {
namespace {

struct ComicOptions {
  MotionInput input;
  std::string plan_path;                             // --plan: "" = none, "-" = standard output
  std::optional<int> panels;                         // --panels N
  std::optional<double> threshold;                   // --threshold T
  bool fit = false;                                  // --fit
  std::string timebar;                               // --timebar WIDTH (a length), "" = none
  std::string cut;                                   // --cut SPEC|@FILE, "" = none
  std::string page;                                  // --page WxH or a name, "" = the layout's page
  std::string layout = std::string(kDefaultLayout);  // --layout NAME|FILE
  std::string floor_map = "auto";                    // --floor-map on|off|auto
  RenderOutput render;                               // -o, --template, --title, --format, --dpi
  std::optional<double> timecode_fps;                // --timecode-fps FPS
  std::string timecode_start;                        // --timecode-start HH:MM:SS:FF
  std::string notes;                                 // --notes FILE.vtt|FILE.srt
  bool notes_cut = false;                            // --notes-cut
  std::string panels_only;                           // --panels-only 3,5-7
};

// --notes-cut: a cue boundary snaps to a tree node boundary at most this far
// away, seconds: half a second, about the length of one step of a walk
// (a cue rarely starts on the exact frame an action does).
constexpr double kNoteCutTolerance = 0.5;

std::string footer() {
  char threshold[32];
  std::snprintf(threshold, sizeof threshold, "%g", kDefaultComplexityThreshold);
  return std::string(
             "Modes (at most one; without one, the default comic collapses every node of the\n"
             "snapshot tree less complex than ") +
         threshold + ", §6.1):\n" +
         "  --panels N     exactly N panels, 1 to the number of leaves of the tree (§6.1)\n"
         "  --threshold T  collapse every node whose combining complexity is below T (§6.1)\n"
         "  --fit          the comic that best fills one page (§6.3)\n"
         "  --timebar W    a comic-guided time bar W long: one row, panels over their frames "
         "(§6.2)\n"
         "  --cut SPEC     the panels of these frame ranges, each a node of the tree, as\n"
         "                 0-120,121-300,301-779 (or @FILE holding them: what `dyncomic\n"
         "                 explore`'s page shows and saves)\n"
         "Comics longer than a page continue over as many pages as they need, rows spread\n"
         "evenly. Margins, panel height, caption band, gutters, header and footer come from\n"
         "the layout. Lengths take a unit: mm, cm, in, pt (1/72 in) or px (1/96 in), as in\n"
         "297mm, 11in, 612pt. Page sizes: WIDTHxHEIGHT (210mmx297mm) or a name: A3, A4, A5,\n"
         "A6, B4, B5, Letter, Legal, Tabloid, Comic, optionally with -landscape.\n"
         "The plan (schema in docs/composition.md) gives every rectangle in points from the\n"
         "page's top-left corner; frames count from 0 at the first frame read (with\n"
         "--frames A:B, frame A of the file).\n"
         "Examples:\n"
         "  dyncomic comic walk.bvh -o walk.pdf\n"
         "  dyncomic comic walk.bvh -o walk.svg --layout figure-strip --template paper --panels 6\n"
         "  dyncomic comic walk.bvh --fit --layout letter-landscape -o walk.png --dpi 200";
}

// The page to plan on: the layout's, its size replaced by --page; a time bar
// has its time axis band below the panels (timebar_page) and, without
// --page, a strip of the layout's margins and bands just big enough for it.
PageGeometry page_geometry(const ComicOptions& options, const PageGeometry& layout_page,
                           std::optional<double> timebar_width) {
  PageGeometry geometry = layout_page;
  if (!options.page.empty()) {
    const PageSize size = page_size_option("--page", options.page);
    geometry.width = size.width;
    geometry.height = size.height;
  }
  if (timebar_width) geometry = timebar_page(geometry, *timebar_width, options.page.empty());
  return geometry;
}

// Everything about the command line that can be checked before reading the motion.
struct CheckedOptions {
  PlanRequest request;
  PageGeometry geometry;
};

CheckedOptions check_options(const ComicOptions& options, const PageGeometry& layout_page) {
  if (options.plan_path.empty() && options.render.output.empty())
    throw UsageError("nothing to write: give -o OUT (.pdf, .svg or .png) and/or --plan FILE");
  CheckedOptions checked;
  std::optional<double> timebar_width;
  if (!options.timebar.empty()) timebar_width = length_option("--timebar", options.timebar);
  using Mode = PlanRequest::Mode;
  if (options.panels) {
    checked.request = {.mode = Mode::kPanels, .panels = *options.panels};
  } else if (options.threshold) {
    checked.request = {.mode = Mode::kThreshold, .threshold = *options.threshold};
  } else if (options.fit) {
    checked.request = {.mode = Mode::kFit};
  } else if (timebar_width) {
    checked.request = {.mode = Mode::kTimebar, .timebar_width = *timebar_width};
  } else if (!options.cut.empty()) {
    checked.request = {.mode = Mode::kCut, .cut = cut_option(options.cut)};
  }
  if (!options.panels_only.empty())
    checked.request.only_panels = parse_panel_selection(options.panels_only);
  if (options.notes_cut && options.notes.empty())
    throw UsageError("--notes-cut: needs --notes FILE (the cues whose boundaries become cuts)");
  checked.geometry = page_geometry(options, layout_page, timebar_width);
  // The planner's own checks, before the motion is read.
  check_plan_request(checked.geometry, checked.request);
  return checked;
}

void run_comic(const ComicOptions& options) {
  name_option_values(
      {{"timebar_width", options.timebar}, {"page", options.page}, {"cut", options.cut}});
  // Everything the command line names is checked before the motion is read.
  const Layout layout = load_layout(options.layout, data_dirs());
  const CheckedOptions checked = check_options(options, layout.geometry);
  std::optional<RenderOptions> render;
  std::optional<ComicTemplate> look;
  if (!options.render.output.empty()) {
    render = render_options(options.render, options.input.path);
    look = load_template(options.render.look, data_dirs());
  }

  const std::string cut_file = options.cut.starts_with('@') ? options.cut.substr(1) : "";
  const std::string inputs[] = {options.input.path, layout.source, look ? look->source : "",
                                options.notes, cut_file};
  check_output_path("-o", options.render.output, inputs);
  check_output_path("--plan", options.plan_path, inputs);
  check_distinct_outputs("-o", options.render.output, "--plan", options.plan_path);

  // The timecode's rate and start, checked as far as they can be without
  // the motion (its rate is the default one).
  std::optional<TimecodeRate> timecode_rate_given;
  if (options.timecode_fps) timecode_rate_given = timecode_rate(*options.timecode_fps);
  if (!options.timecode_start.empty())
    parse_timecode(options.timecode_start, timecode_rate_given.value_or(timecode_rate(120)));
  std::optional<CueTrack> notes;
  if (!options.notes.empty()) notes = read_cue_file(options.notes);

  const Poses poses = load_poses(options.input);
  const BodyAnalysis body = analyze_body(poses);
  // Pages that read right to left show travel right to left (manga).
  const SnapshotTree tree = build_snapshot_tree(
      poses, body, {.threads = options.input.jobs, .right_to_left = layout.geometry.right_to_left});
  TimecodeClock clock = default_timecode_clock(poses);
  if (timecode_rate_given) clock.rate = *timecode_rate_given;
  if (!options.timecode_start.empty())
    clock.start = parse_timecode(options.timecode_start, clock.rate);
  PlanRequest request = checked.request;
  if (options.notes_cut) {
    // Cue boundaries as frames of the comic (0 at the first frame read).
    for (const double t : cue_boundaries(*notes)) {
      const double frame = std::round(t / poses.frame_time) - poses.first_source_frame;
      if (frame > 0 && frame < poses.frame_count)
        request.preferred_frames.push_back(static_cast<int>(frame));
    }
    request.preferred_tolerance =
        static_cast<int>(std::lround(kNoteCutTolerance / poses.frame_time));
  }
  // A floor map on every page where asked (or, by default, where the body
  // travels), above the rows in the header band.
  const bool floor_map = checked.request.mode != PlanRequest::Mode::kTimebar &&
                         shows_floor_map(floor_map_mode(options.floor_map), layout, poses,
                                         body.body, tree.nodes[tree.root].snapshot);
  const PageLayout plan = plan_pages(
      tree, floor_map ? geometry_with_floor_map(checked.geometry, layout) : checked.geometry,
      request);
  // Render before writing anything, so a failure leaves no output behind.
  std::string drawing;
  if (render) {
    Layout page = layout;
    page.geometry = checked.geometry;
    const ComicSection section{&poses, &body.body, &tree, &plan,
                               "",     floor_map,  clock, notes ? &*notes : nullptr};
    const ComicDocument document =
        checked.request.mode == PlanRequest::Mode::kTimebar
            ? make_timebar_document(
                  section, page,
                  options.render.title.empty() ? motion_name(poses) : options.render.title, false)
            : make_comic_document(std::span(&section, 1), page, options.render.title);
    drawing = render_document(document, *look, *render);
  }
  if (!options.plan_path.empty()) write_output(options.plan_path, page_layout_json(plan));
  if (render) {
    write_output(options.render.output, drawing);
    report_written(options.render.output, describe_plan(plan) + " (" + plan.mode + ")");
  }
}

}  // namespace

void add_comic_command(CLI::App& app) {
  auto options = std::make_shared<ComicOptions>();
  auto* command = app.add_subcommand(
      "comic",
      "Draw a full-frame comic of a motion on pages: PDF, SVG or PNG (-o), plan as JSON (--plan)");
  add_motion_input(*command, options->input);
  add_jobs_option(*command, options->input.jobs);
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
  auto* cut = command
                  ->add_option("--cut", options->cut,
                               "Exactly the panels of these frame ranges, each a node of the "
                               "snapshot tree, covering the frames in order: "
                               "0-120,121-300,301-779, or @FILE holding them (a plan file of "
                               "dyncomic explore's page; # starts a comment)")
                  ->type_name("SPEC|@FILE");
  command
      ->add_option("--page", options->page,
                   "Page size WIDTHxHEIGHT with units (210mmx297mm) or a name (A4, Letter, "
                   "A4-landscape, ...) instead of the layout's; with --timebar and no --page, a "
                   "strip just big enough for the bar")
      ->type_name("WxH");
  command
      ->add_option("--layout", options->layout,
                   "Pages: a shipped layout (a4-storyboard, letter-landscape, figure-strip, "
                   "comic-book, manga) or an XML file (docs/layout-format.md); default "
                   "a4-storyboard")
      ->type_name("NAME|FILE");
  command
      ->add_option("--floor-map", options->floor_map,
                   "A floor map on every page (the body's path seen from above, each panel's "
                   "stretch numbered): on, off, or auto (where the body travels; the default). "
                   "Needs a layout with a <floor-map> place (a4-storyboard, "
                   "letter-landscape)")
      ->check(CLI::IsMember({"on", "off", "auto"}))
      ->type_name("on|off|auto");
  command
      ->add_option("--timecode-fps", options->timecode_fps,
                   "Rate of {timecode} in captions: 23.976, 24, 25, 29.97 (drop-frame), 30, 48, "
                   "50, 59.94 (drop-frame), 60 or 120; default the motion's rate rounded to one "
                   "of them")
      ->type_name("FPS");
  command
      ->add_option("--timecode-start", options->timecode_start,
                   "Timecode of the motion's first frame, HH:MM:SS:FF (01:00:00:00); default "
                   "00:00:00:00")
      ->type_name("TC");
  command
      ->add_option("--notes", options->notes,
                   "Notes under the panels from a caption track, WebVTT (.vtt) or SubRip (.srt): "
                   "each panel's {note} shows the cues overlapping its frames")
      ->type_name("FILE");
  command->add_flag("--notes-cut", options->notes_cut,
                    "Cue boundaries of --notes become cuts: each splits the panel across the "
                    "nearest tree node boundary within 0.5 s");
  command
      ->add_option("--panels-only", options->panels_only,
                   "Print only these panels of the comic, keeping their numbers: a list such "
                   "as 3,5-7")
      ->type_name("LIST");
  add_render_output(*command, options->render, /*output_required=*/false, "the motion's name");
  panels->excludes(threshold)->excludes(fit)->excludes(timebar);
  threshold->excludes(fit)->excludes(timebar);
  fit->excludes(timebar);
  for (auto* mode : {panels, threshold, fit, timebar}) cut->excludes(mode);
  command->footer(footer());
  command->callback([options] { run_comic(*options); });
}

}  // namespace dyncomic::cli
