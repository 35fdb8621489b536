// Placeholder until the stage that owns `dyncomic comic` lands; replaced, not extended.
#include "cli/commands.h"

namespace dyncomic::cli {

void add_comic_command(CLI::App& app) {
  auto* command = app.add_subcommand("comic", "(not yet available)");
  command->callback([] { throw UsageError("'comic' is not implemented yet"); });
}

}  // namespace dyncomic::cli
