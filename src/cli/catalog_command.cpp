// `dyncomic catalog PATH... -o BOOK.pdf`: a motion library as one book, a
// motion per row as its full-frame comic (§6.1's motion database browser,
// §6.3's window of one row).
//
// The motions are read and their trees built on a pool of -j workers (each
// tree single-threaded), through the tree cache unless --no-cache; the book
// is composed once all are done, in the order of the inputs, so its bytes do
// not depend on -j or the cache.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <thread>
#include <unistd.h>
#include <vector>

#include "dyncomic/catalog/catalog_book.h"
#include "dyncomic/catalog/catalog_motion.h"
#include "dyncomic/catalog/library.h"
#include "dyncomic/catalog/tree_cache.h"
#include "dyncomic/cli/commands.h"
#include "dyncomic/cli/data_folders.h"
#include "dyncomic/cli/motion_input.h"
#include "dyncomic/cli/number_text.h"
#include "dyncomic/cli/option_values.h"
#include "dyncomic/cli/output.h"
#include "dyncomic/cli/render_output.h"
#include "dyncomic/common/ascii.h"
#include "dyncomic/compose/page_planner.h"
#include "dyncomic/explore/catalog_page.h"
#include "dyncomic/layout/resources.h"
#include "dyncomic/render/document_renderer.h"

namespace dyncomic::cli {
namespace {

namespace fs = std::filesystem;

// The layout a catalog takes without --layout.
constexpr const char* kDefaultCatalogLayout = "a4-catalog";
// The most workers -j takes: more than any machine's cores, few enough that
// a typo (-j 10000) starts no storm of threads.
constexpr int kMaxWorkers = 256;

struct CatalogOptions {
  std::vector<std::string> paths;  // files and folders
  std::string manifest;            // --manifest FILE.csv
  std::string layout = kDefaultCatalogLayout;
  std::string plan_path;  // --plan FILE|-
  std::string group_by;   // --group-by COLUMN|folder
  std::string sort = "name";
  int rows_per_motion = 1;
  int jobs = 0;       // -j; 0: the number of cores
  std::string cache;  // --cache DIR; "": the default folder
  bool no_cache = false, quiet = false, strict = false;
  std::string up;  // --up
  double fps = 0;  // --fps
  RenderOutput render;
};

// $XDG_CACHE_HOME/dyncomic, else ~/.cache/dyncomic; nullopt where neither is known.
std::optional<fs::path> default_cache_dir() {
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg != nullptr && *xdg == '/')
    return fs::path(xdg) / "dyncomic";
  if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0')
    return fs::path(home) / ".cache" / "dyncomic";
  return std::nullopt;
}

std::string clock_text(double seconds) {
  const int s = static_cast<int>(seconds + 0.5);
  char text[32];
  std::snprintf(text, sizeof text, "%d:%02d", s / 60, s % 60);
  return text;
}

// The progress line on a terminal: done/total, rate, ETA, the file just done.
class Progress {
 public:
  Progress(bool terminal) : terminal_(terminal), start_(std::chrono::steady_clock::now()) {}

  void update(const CatalogProgress& p) {
    if (!terminal_) return;
    const double seconds = elapsed();
    const double rate = seconds > 0 ? p.done / seconds : 0;
    const double eta = rate > 0 ? (p.total - p.done) / rate : 0;
    std::string current = fs::path(p.current).filename().string();
    if (current.size() > 40) current = current.substr(0, 37) + "...";
    std::fprintf(stderr, "\r\x1b[K[%d/%d] %s motions/s, ETA %s%s%s", p.done, p.total,
                 number_text("%.1f", rate).c_str(), clock_text(eta).c_str(),
                 current.empty() ? "" : "  ", current.c_str());
    std::fflush(stderr);
  }
  void finish() {
    if (terminal_) std::fprintf(stderr, "\r\x1b[K");
  }
  double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  bool terminal_;
  std::chrono::steady_clock::time_point start_;
};

// Whether -o asks for the catalog page (docs/catalog.md): --format html, or
// no --format and an .html or .htm output.
bool wants_page(const RenderOutput& output) {
  if (!output.format.empty()) return ascii_lower(output.format) == "html";
  const std::string extension = ascii_lower(fs::path(output.output).extension().string());
  return extension == ".html" || extension == ".htm";
}

// The catalog page's rows, in the book's order (its sections and sorting).
std::vector<CatalogPageRow> page_rows(const CatalogBook& book,
                                      std::vector<CatalogMotion>& motions) {
  std::vector<CatalogPageRow> rows;
  rows.reserve(book.placements.size());
  for (const CatalogPlacement& placed : book.placements) {
    CatalogMotion& motion = motions[static_cast<std::size_t>(placed.motion)];
    CatalogPageRow row;
    row.path = motion.entry.path;
    row.title = motion.entry.display_title();
    row.description = motion.entry.description;
    row.tags = motion.entry.tags;
    row.columns = motion.entry.columns;
    if (placed.section >= 0) row.section = book.sections[static_cast<std::size_t>(placed.section)];
    row.frame_count = motion.frame_count;
    row.frame_time = motion.frame_time;
    row.tree_data = std::move(motion.page_data);
    rows.push_back(std::move(row));
  }
  return rows;
}

std::string footer() {
  return "Inputs: files (any motion format, whatever the extension) and folders (every file\n"
         "below them with a motion extension: .bvh .fbx .gltf .glb .dae .npy .npz .json; a\n"
         ".json beside a motion of the same name is its annotation and left out), in natural\n"
         "order; or --manifest FILE.csv: a header row, a 'path' column (relative to the CSV)\n"
         "and optionally 'title', 'description', 'tags' and any others, shown in the motion's\n"
         "caption band.\n"
         "Each motion is one block: a heading (title, duration, frames), its full-frame comic\n"
         "chosen to fill --rows-per-motion rows of the content width (§6.3), the caption band.\n"
         "The PDF is a book: an index at the front with every motion's page, an outline entry\n"
         "per section and motion, page numbers, the titles as text. SVG and PNG: every page\n"
         "stacked on one canvas, one under another, as `comic` writes them. HTML (-o PAGE.html):\n"
         "one self-contained page, a row per motion, each row's comic lengthened and shortened\n"
         "by dragging its edge (§6.1), a filter over titles, descriptions and tags.\n"
         "Motions that cannot be read are left out, their errors on stderr and on a last page\n"
         "'Not included'; the book is written and the exit status is 1 (--strict: nothing is\n"
         "written at the first one).\n"
         "Trees are cached in $XDG_CACHE_HOME/dyncomic (else ~/.cache/dyncomic), keyed by the\n"
         "file's content, the reader options and the version; for a PDF, each motion's drawn\n"
         "rows too (keyed also by the template and the layout), so a second run only composes.\n"
         "`dyncomic tree --cache DIR FILE` fills the same cache one file at a time (a cluster's\n"
         "jobs).\n"
         "Examples:\n"
         "  dyncomic catalog mocap/ -o library.pdf --group-by folder\n"
         "  dyncomic catalog --manifest shots.csv -o shots.pdf --layout letter-catalog\n"
         "  dyncomic catalog ours.bvh baseline.bvh truth.bvh -o compare.pdf --sort path";
}

void run_catalog(const CatalogOptions& options) {
  name_option_values({{"sort", options.sort}, {"group_by", options.group_by}});
  if (options.render.output.empty() && options.plan_path.empty())
    throw UsageError("nothing to write: give -o OUT (.pdf, .svg or .png) and/or --plan FILE");
  if (options.paths.empty() == options.manifest.empty())
    throw UsageError(options.paths.empty()
                         ? "no motions: give files or folders, or --manifest FILE.csv"
                         : "give either files and folders or --manifest, not both");
  if (options.rows_per_motion < 1 || options.rows_per_motion > 20)
    throw UsageError("--rows-per-motion " + std::to_string(options.rows_per_motion) +
                     ": expected 1 to 20");
  if (options.jobs < 0 || options.jobs > kMaxWorkers)
    throw UsageError("-j " + std::to_string(options.jobs) + ": expected 1 to " +
                     std::to_string(kMaxWorkers) + " (0: the number of cores)");
  const Layout layout = load_layout(options.layout, data_dirs());
  std::optional<RenderOptions> render;
  std::optional<ComicTemplate> look;
  const std::string first_input =
      options.manifest.empty() ? options.paths.front() : options.manifest;
  const bool page = !options.render.output.empty() && wants_page(options.render);
  if (!options.render.output.empty()) {
    if (!page) render = render_options(options.render, first_input);
    look = load_template(options.render.look, data_dirs());
  }
  std::vector<std::string> inputs = options.paths;
  if (!options.manifest.empty()) inputs.push_back(options.manifest);
  check_output_path("-o", options.render.output, inputs);
  check_output_path("--plan", options.plan_path, inputs);
  check_distinct_outputs("-o", options.render.output, "--plan", options.plan_path);

  MotionInput input;
  input.up = options.up;
  input.fps = options.fps;
  CatalogBuildOptions build_options;
  build_options.load = load_options(input);
  build_options.rows_geometry = motion_rows_geometry(layout.geometry, options.rows_per_motion);
  build_options.strict = options.strict;
  build_options.describe_input_error = describe_input_error;
  build_options.threads = options.jobs > 0
                              ? options.jobs
                              : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  if (page) {
    // Each motion's whole tree as the page's row, made on the workers.
    build_options.page_data = [](const TreeWithScenes& read, const PageLayout& plan) {
      Cut first_view;
      for (const PageLayoutPage& p : plan.pages)
        for (const RowLayout& row : p.rows)
          for (const PanelPlacement& panel : row.panels) first_view.nodes.push_back(panel.node);
      return catalog_tree_data(read.tree, read.scenes, first_view);
    };
  }
  if (render && render->format == OutputFormat::kPdf) {
    // The rows drawn on the workers and kept in the cache: the book's
    // drawing is then mostly theirs, in parallel, and none of it on a warm run.
    build_options.rows_drawing = CatalogRowsDrawing{
        .look = read_file_bytes(look->source),
        .draw =
            [&look](std::span<const PanelContent> panels, const Rect& box,
                    const std::string& subject) {
              return render_panels_pdf(panels, box, *look, subject);
            },
        .check = [](std::string_view pdf, const Rect& box,
                    const std::string& subject) { return is_panels_pdf(pdf, box, subject); }};
  }
  if (!options.no_cache)
    build_options.cache = options.cache.empty() ? default_cache_dir() : fs::path(options.cache);
  // The planner's checks of the rows' window, before any motion is read.
  check_plan_request(build_options.rows_geometry, PlanRequest{.mode = PlanRequest::Mode::kFit});

  const std::vector<CatalogEntry> entries = options.manifest.empty()
                                                ? collect_motion_files(options.paths)
                                                : read_manifest(options.manifest);
  if (entries.empty())
    throw InputError({options.paths.front(), 0, 0},
                     "holds no motion files (.bvh, .fbx, .gltf, .glb, .dae, .npy, .npz, .json)");

  CatalogBookOptions book_options;
  book_options.title = options.render.title;
  book_options.group_by = options.group_by;
  book_options.sort = options.sort;
  book_options.rows_per_motion = options.rows_per_motion;
  check_catalog_book_options(entries, book_options);

  Progress progress(!options.quiet && ::isatty(STDERR_FILENO) != 0);
  CatalogBuild build = build_catalog_motions(entries, build_options,
                                             [&](const CatalogProgress& p) { progress.update(p); });
  progress.finish();
  for (const CatalogFailure& failure : build.failures) std::cerr << failure.message << "\n";
  if (options.strict && !build.failures.empty())
    throw InputError({build.failures.front().entry.path, 0, 0},
                     "--strict: the catalog was not written");

  const CatalogBook book = make_catalog_book(build.motions, build.failures, layout, book_options);
  std::string drawing;
  if (render) drawing = render_document(book.document, *look, *render);
  if (!options.plan_path.empty())
    write_output(options.plan_path, catalog_plan_json(book, build.motions, build.failures));
  int cached = 0, rows_cached = 0;
  for (const CatalogMotion& motion : build.motions) {
    cached += motion.from_cache ? 1 : 0;
    rows_cached += motion.rows_from_cache ? 1 : 0;
  }
  if (page) {
    CatalogPageRequest request;
    request.title =
        options.render.title.empty() ? std::string(kDefaultCatalogTitle) : options.render.title;
    for (const CatalogFailure& failure : build.failures)
      request.not_included.push_back(failure.message);
    const std::vector<CatalogPageRow> rows = page_rows(book, build.motions);
    write_output(options.render.output, catalog_html(rows, *look, request));
    if (!options.quiet)
      report_written(options.render.output, std::to_string(rows.size()) + " motions on one page");
  }
  if (render) {
    write_output(options.render.output, drawing);
    if (!options.quiet)
      report_written(options.render.output, std::to_string(build.motions.size()) + " motions on " +
                                                std::to_string(book.document.pages.size()) +
                                                " pages");
  }
  if (!options.quiet)
    std::cerr << "catalog: " << build.motions.size() << " of " << entries.size() << " motions ("
              << cached << " trees"
              << (build_options.rows_drawing ? " and " + std::to_string(rows_cached) + " drawn rows"
                                             : std::string())
              << " from the cache), " << build.failures.size() << " not included, "
              << build_options.threads << " workers, " << number_text("%.1f", progress.elapsed())
              << " s\n";
  if (!build.failures.empty()) {
    const char* listed = render ? " (listed on the last page)"
                         : page ? " (listed at the foot of the page)"
                                : " (listed in the plan's not_included)";
    throw IncompleteOutput("catalog: " + std::to_string(build.failures.size()) + " of " +
                           std::to_string(entries.size()) +
                           " motions could not be read and were left out" + listed);
  }
}

}  // namespace

void add_catalog_command(CLI::App& app) {
  auto options = std::make_shared<CatalogOptions>();
  auto* command = app.add_subcommand(
      "catalog",
      "A motion library as one book: a motion per row as its full-frame comic (PDF, SVG, PNG)");
  command->footer(footer());
  command->add_option("paths", options->paths, "Motion files and folders (recursive)")
      ->type_name("PATH...");
  command
      ->add_option("--manifest", options->manifest,
                   "A CSV of the motions: path (relative to it), title, description, tags, ...")
      ->type_name("FILE.csv");
  add_render_output(*command, options->render, false,
                    "'" + std::string(kDefaultCatalogTitle) + "'");
  // The catalog also writes the interactive page.
  command->get_option("--output")
      ->description(
          "Output file: .pdf, .svg, .png or .html (the catalog page; '-' for standard "
          "output)");
  command->get_option("--format")
      ->description("pdf, svg, png or html, when the output's extension does not say");
  command
      ->add_option("--layout", options->layout,
                   "Pages: a shipped layout (a4-catalog, letter-catalog, ...) or an XML file; "
                   "default a4-catalog")
      ->type_name("NAME|FILE");
  command
      ->add_option("--plan", options->plan_path,
                   "Write the book's plan as JSON to FILE ('-': standard output): every motion's "
                   "page and panels with their frames")
      ->type_name("FILE");
  command
      ->add_option("--group-by", options->group_by,
                   "Sections with a heading: 'folder' or a manifest column (tags, ...)")
      ->type_name("COLUMN");
  command
      ->add_option("--sort", options->sort,
                   "Order in a section: name (natural, the default), duration, or a column")
      ->type_name("KEY");
  command
      ->add_option("--rows-per-motion", options->rows_per_motion,
                   "Rows each motion's comic fills (default 1)")
      ->type_name("K");
  command
      ->add_option("-j,--jobs", options->jobs,
                   "Motions read and trees built at once (default: the number of cores)")
      ->type_name("N");
  command
      ->add_option(
          "--cache", options->cache,
          "The cache folder of trees and drawn rows (default $XDG_CACHE_HOME/dyncomic, else "
          "~/.cache/dyncomic)")
      ->type_name("DIR");
  command
      ->add_flag("--no-cache", options->no_cache, "Build every tree and draw every row; keep none")
      ->excludes("--cache");
  command->add_flag("--quiet", options->quiet, "No progress and no summary on stderr");
  command->add_flag("--strict", options->strict,
                    "Stop at the first motion that cannot be read and write nothing");
  command->add_option("--up", options->up, "The files' up axis (y, z, -y, ...; default detected)")
      ->type_name("AXIS");
  command->add_option("--fps", options->fps, "Frames per second instead of the files' own")
      ->type_name("FPS");
  command->callback([options] { run_catalog(*options); });
}

}  // namespace dyncomic::cli
