// Placeholder until the stage that owns `dyncomic demo` lands; replaced, not extended.
#include "cli/commands.h"

namespace dyncomic::cli {

void add_demo_command(CLI::App& app) {
  auto* command = app.add_subcommand("demo", "(not yet available)");
  command->callback([] { throw UsageError("'demo' is not implemented yet"); });
}

}  // namespace dyncomic::cli
