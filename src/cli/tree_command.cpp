// Placeholder until the stage that owns `dyncomic tree` lands; replaced, not extended.
#include "cli/commands.h"

namespace dyncomic::cli {

void add_tree_command(CLI::App& app) {
  auto* command = app.add_subcommand("tree", "(not yet available)");
  command->callback([] { throw UsageError("'tree' is not implemented yet"); });
}

}  // namespace dyncomic::cli
