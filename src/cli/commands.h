// The subcommands of `dyncomic`, one file each. Each adds itself to the app;
// its callback throws InputError for bad input (exit 1) and UsageError for a
// bad combination of options (exit 2); main() turns both into one line on
// stderr.
#pragma once

#include <initializer_list>
#include <stdexcept>
#include <string>
#include <utility>

#include <CLI/CLI.hpp>

#include "dyncomic/common/error.h"

namespace dyncomic::cli {

// A command line that parses but makes no sense ("--frames 9:3"). Exit code 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The output is written, but some of the input was left out of it (a
// catalog's unreadable motions, each already reported on its own located
// line). Exit code 1; the message sums up, blaming no single file.
class IncompleteOutput : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A library RequestError in the words of the command line: its field as the
// option that set it ("frames" → "--frames 9:3: the first frame is after
// the last"). Every command's options map here, in one table.
std::string describe_request_error(const RequestError& error);

// The option that sets a library field ("fps" → "--fps"); the field itself
// where no option sets it.
std::string option_for_field(const std::string& field);

// An InputError as the command line prints it: "file:line: message", with
// the option of its remedy where it has one ("... to read the file anyway
// (--fps)").
std::string describe_input_error(const InputError& error);

// What the user typed for the options behind some library fields, so that
// a RequestError quotes it ("--timebar 200mm: ...") rather than the value
// the library was given ("566.929 pt"). A command sets it before calling
// the library; an empty text is not recorded.
void name_option_values(std::initializer_list<std::pair<std::string, std::string>> given);

void add_info_command(CLI::App& app);
void add_poses_command(CLI::App& app);
void add_tree_command(CLI::App& app);
void add_comic_command(CLI::App& app);
void add_timebar_command(CLI::App& app);
void add_demo_command(CLI::App& app);
void add_catalog_command(CLI::App& app);
void add_explore_command(CLI::App& app);

}  // namespace dyncomic::cli
