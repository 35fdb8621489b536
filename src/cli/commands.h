// The subcommands of `dyncomic`, one file each. Each adds itself to the app;
// its callback throws InputError for bad input (exit 1) and UsageError for a
// bad combination of options (exit 2); main() turns both into one line on
// stderr.
#pragma once

#include <stdexcept>
#include <string>

#include <CLI/CLI.hpp>

#include "dyncomic/common/error.h"

namespace dyncomic::cli {

// A command line that parses but makes no sense ("--frames 9:3"). Exit code 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A library RequestError in the words of the command line: its field as the
// option that set it ("frames" → "--frames 9:3: the first frame is after
// the last"). Every command's options map here, in one table.
std::string describe_request_error(const RequestError& error);

void add_info_command(CLI::App& app);
void add_poses_command(CLI::App& app);
void add_tree_command(CLI::App& app);
void add_comic_command(CLI::App& app);
void add_timebar_command(CLI::App& app);
void add_demo_command(CLI::App& app);

}  // namespace dyncomic::cli
