// Options shared by the commands that draw (comic, timebar, demo): where the
// drawing goes, in which format and look, and the checks of them that can
// run before any motion is read.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "dyncomic/compose/page_layout.h"
#include "dyncomic/layout/comic_template.h"
#include "dyncomic/render/output_format.h"

namespace dyncomic::cli {

struct RenderOutput {
  std::string output;  // -o: a file, "-" for standard output; "" = not asked for
  std::string look;    // --template: a shipped name or an XML file
  std::string title;   // --title
  std::string format;  // --format: "" = from the output's extension
  double dpi = 150;    // --dpi, PNG only
};

// Adds -o/--output (required when `output_required`), --template, --title,
// --format and --dpi. `default_title` describes --title's default in --help.
void add_render_output(CLI::App& command, RenderOutput& output, bool output_required,
                       const std::string& default_title);

// The format and resolution to render with; throws UsageError for an
// extension or --format that names no format, or a --dpi out of range.
// The document date is $SOURCE_DATE_EPOCH, else the modification time of
// `motion_path` (so the same file gives the same bytes on every run).
RenderOptions render_options(const RenderOutput& output, const std::string& motion_path);

// "3 pages, 41 panels": what a plan holds, for messages.
std::string describe_plan(const PageLayout& plan);

// "wrote FILE: ..." on stderr, so a user sees what was made.
void report_written(const std::string& output, const std::string& what);

}  // namespace dyncomic::cli
