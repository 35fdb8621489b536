#include "dyncomic/cli/render_output.h"

#include <iostream>

#include "dyncomic/cli/commands.h"
#include "dyncomic/cli/data_folders.h"
#include "dyncomic/layout/resources.h"

namespace dyncomic::cli {

void add_render_output(CLI::App& command, RenderOutput& output, bool output_required,
                       const std::string& default_title) {
  auto* option = command
                     .add_option("-o,--output", output.output,
                                 "Output file: .pdf, .svg or .png ('-' for standard output)")
                     ->type_name("OUT");
  if (output_required) option->required();
  output.look = std::string(kDefaultTemplate);
  command
      .add_option("--template", output.look,
                  "Look: a shipped template (classic, paper, blueprint) or an XML file "
                  "(docs/template-format.md); default classic")
      ->type_name("NAME|FILE");
  command.add_option("--title", output.title,
                     "Title (PDF title, {title} in headers); default " + default_title);
  command
      .add_option("--format", output.format,
                  "pdf, svg or png, when the output's extension does not say")
      ->type_name("FORMAT");
  command.add_option("--dpi", output.dpi, "Pixels per inch of PNG output (default 150)");
}

RenderOptions render_options(const RenderOutput& output, const std::string& motion_path) {
  const auto format = choose_output_format(output.output, output.format);
  if (!format) {
    throw UsageError(
        output.format.empty()
            ? "-o " + output.output +
                  ": the extension says no format (use .pdf, .svg or .png, or --format)"
            : "--format " + output.format + ": expected pdf, svg or png");
  }
  RenderOptions options;
  options.format = *format;
  options.dpi = output.dpi;
  check_render_options(options);
  // The date is the caller's to choose, so the same inputs give the same bytes.
  options.timestamp = source_date_epoch();
  if (!options.timestamp) options.timestamp = file_timestamp(motion_path);
  return options;
}

std::string describe_plan(const PageLayout& plan) {
  std::size_t panels = 0;
  for (const PageLayoutPage& page : plan.pages)
    for (const RowLayout& row : page.rows) panels += row.panels.size();
  const auto count = [](std::size_t n, const char* noun) {
    return std::to_string(n) + " " + noun + (n == 1 ? "" : "s");
  };
  return count(plan.pages.size(), "page") + ", " + count(panels, "panel");
}

void report_written(const std::string& output, const std::string& what) {
  std::cerr << "wrote " << (output == "-" ? "standard output" : output) << ": " << what << "\n";
}

}  // namespace dyncomic::cli
