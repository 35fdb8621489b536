// dyncomic: dynamic comics from 3D skeletal animation.
//
// Exit codes: 0 success, 1 bad input (one line "file:line[:col]: message"),
// 2 bad usage.
//
// Built twice (cli/hand_over.h): as dyncomic-full, every command; with
// DYNCOMIC_FRONT as dyncomic, which runs info, poses and tree and hands the
// rest to dyncomic-full.
#include <algorithm>
#include <cstdio>
#include <exception>
#include <iostream>

#include <CLI/CLI.hpp>

#include "dyncomic/cli/commands.h"
#include "dyncomic/cli/output.h"
#include "dyncomic/common/error.h"
#include "dyncomic/common/version.h"
#if DYNCOMIC_FRONT
#include "dyncomic/cli/hand_over.h"
#endif

int main(int argc, char** argv) {
#if DYNCOMIC_FRONT
  dyncomic::cli::keep_command_line(argc, argv);
  if (argc < 2 || !dyncomic::cli::front_runs(argv[1])) dyncomic::cli::hand_over();
#endif
  CLI::App app{
      "dyncomic turns 3D skeletal animation (BVH motion capture) into dynamic comics:\n"
      "a tree of 2D snapshots (Choi et al. 2013) from which it lays out full-frame comics\n"
      "of any length and publishes them as PDF, SVG or PNG pages.",
      "dyncomic"};
  app.set_version_flag("--version", "dyncomic " + std::string(dyncomic::version()));
  app.require_subcommand(1);
  app.fallthrough(false);
  app.footer("Run 'dyncomic COMMAND --help' for the options of one command.");

  dyncomic::cli::add_info_command(app);
  dyncomic::cli::add_poses_command(app);
  dyncomic::cli::add_tree_command(app);
#if !DYNCOMIC_FRONT
  dyncomic::cli::add_comic_command(app);
  dyncomic::cli::add_timebar_command(app);
  dyncomic::cli::add_demo_command(app);
  dyncomic::cli::add_catalog_command(app);
  dyncomic::cli::add_explore_command(app);
#endif

  // CLI11 would answer a mistyped command with "A subcommand is required";
  // name it instead.
  if (argc > 1 && argv[1][0] != '-') {
    const auto commands = app.get_subcommands([](const CLI::App*) { return true; });
    const bool known = std::any_of(commands.begin(), commands.end(),
                                   [&](const CLI::App* c) { return c->get_name() == argv[1]; });
    if (!known) {
      std::string names;
      for (const CLI::App* c : commands) names += (names.empty() ? "" : ", ") + c->get_name();
      std::cerr << "dyncomic: unknown command '" << argv[1] << "' (commands: " << names
                << "; see dyncomic --help)\n";
      return 2;
    }
  }

  dyncomic::cli::remove_temporary_output_on_signals();
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  } catch (const dyncomic::cli::UsageError& e) {
    std::cerr << "dyncomic: " << e.what() << "\n";
    return 2;
  } catch (const dyncomic::cli::IncompleteOutput& e) {
    std::cerr << "dyncomic: " << e.what() << "\n";
    return 1;
  } catch (const dyncomic::RequestError& e) {
    std::cerr << "dyncomic: " << dyncomic::cli::describe_request_error(e) << "\n";
    return 2;
  } catch (const dyncomic::InputError& e) {
    std::cerr << dyncomic::cli::describe_input_error(e) << "\n";
    return 1;
  } catch (const std::bad_alloc&) {
    std::cerr << "dyncomic: out of memory\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "dyncomic: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
