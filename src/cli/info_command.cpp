// Placeholder until the stage that owns `dyncomic info` lands; replaced, not extended.
#include "cli/commands.h"

namespace dyncomic::cli {

void add_info_command(CLI::App& app) {
  auto* command = app.add_subcommand("info", "(not yet available)");
  command->callback([] { throw UsageError("'info' is not implemented yet"); });
}

}  // namespace dyncomic::cli
