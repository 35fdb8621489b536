// Placeholder until the stage that owns `dyncomic poses` lands; replaced, not extended.
#include "cli/commands.h"

namespace dyncomic::cli {

void add_poses_command(CLI::App& app) {
  auto* command = app.add_subcommand("poses", "(not yet available)");
  command->callback([] { throw UsageError("'poses' is not implemented yet"); });
}

}  // namespace dyncomic::cli
