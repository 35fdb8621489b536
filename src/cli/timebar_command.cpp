// Placeholder until the stage that owns `dyncomic timebar` lands; replaced, not extended.
#include "cli/commands.h"

namespace dyncomic::cli {

void add_timebar_command(CLI::App& app) {
  auto* command = app.add_subcommand("timebar", "(not yet available)");
  command->callback([] { throw UsageError("'timebar' is not implemented yet"); });
}

}  // namespace dyncomic::cli
