// What an installed or copied `dyncomic` relies on: its data beside it
// (../share/dyncomic), never the clone it was built from, and a bash
// completion that knows every option of every command.
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <unistd.h>

#include <gtest/gtest.h>

#include "support/run_command.h"
#include "support/shared_data.h"

namespace dyncomic {
namespace {

namespace fs = std::filesystem;

std::string read_file(const fs::path& path) {
  std::ifstream file(path);
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

// The options a command's --help lists ("-o,--output" gives both).
std::set<std::string> options_of(const std::string& command) {
  const auto help = testing::run_dyncomic({command, "--help"});
  EXPECT_EQ(help.exit_code, 0);
  std::set<std::string> options;
  const std::regex option(R"((?:^|\s|,)(--?[a-z][a-z-]*))");
  std::istringstream lines(help.out);
  for (std::string line; std::getline(lines, line);) {
    if (!line.starts_with("  -")) continue;
    const std::string names = line.substr(0, line.find_first_of(' ', 2));
    for (std::sregex_iterator it(names.begin(), names.end(), option), end; it != end; ++it)
      options.insert((*it)[1]);
  }
  options.erase("-h");
  options.erase("--help");
  return options;
}

TEST(Packaging, BashCompletionNamesEveryOptionOfEveryCommand) {
  const std::string script =
      read_file(testing::project_data_dirs().front() / "packaging/dyncomic.bash-completion");
  ASSERT_FALSE(script.empty());
  // The option groups the script shares between commands, expanded.
  std::map<std::string, std::string> groups;
  for (const char* group : {"motion", "drawing"}) {
    const std::regex definition(std::string("local ") + group + "=\"([^\"]*)\"");
    std::smatch match;
    ASSERT_TRUE(std::regex_search(script, match, definition)) << group;
    groups["$" + std::string(group)] = match[1];
  }
  for (const char* command : {"info", "poses", "tree", "comic", "timebar", "demo", "catalog"}) {
    SCOPED_TRACE(command);
    std::smatch match;
    ASSERT_TRUE(std::regex_search(
        script, match, std::regex(std::string("\\n\\s+") + command + R"re(\) opts="([^"]*)")re")));
    std::string opts = match[1];
    for (const auto& [name, expansion] : groups)
      for (std::size_t at; (at = opts.find(name)) != std::string::npos;)
        opts.replace(at, name.size(), expansion);
    std::set<std::string> completed;
    std::istringstream words(opts);
    for (std::string word; words >> word;) completed.insert(word);
    const std::set<std::string> options = options_of(command);
    EXPECT_GE(options.size(), 2u);
    for (const std::string& option : options)
      EXPECT_TRUE(completed.contains(option)) << option << " is not completed";
    for (const std::string& word : completed)
      EXPECT_TRUE(options.contains(word)) << word << " is completed but no option";
  }
}

// A copy of the binary finds its data in ../share/dyncomic beside it, and
// nowhere else: not in the source tree it was built from.
TEST(Packaging, ACopiedBinaryFindsItsDataBesideItselfOnly) {
  const fs::path root =
      fs::temp_directory_path() / ("dyncomic-copied-" + std::to_string(::getpid()));
  fs::remove_all(root);
  fs::create_directories(root / "bin");
  fs::copy_file(DYNCOMIC_EXE, root / "bin/dyncomic");
  const std::string exe = (root / "bin/dyncomic").string();
  const std::string out = (root / "demo.pdf").string();

  const auto alone = testing::run_program(exe, {"demo", "-o", out});
  EXPECT_EQ(alone.exit_code, 1);
  EXPECT_TRUE(
      alone.err.starts_with("examples/walk_and_wave.bvh: the shipped example motion is in "
                            "none of the data folders (searched: " +
                            (root / "share/dyncomic").string() + ")"))
      << alone.err;
  EXPECT_FALSE(fs::exists(out));

  const fs::path data = root / "share/dyncomic";
  fs::create_directories(data);
  const fs::path source = testing::project_data_dirs().front();
  for (const char* folder : {"layouts", "templates", "fonts", "examples"})
    fs::create_directory_symlink(source / folder, data / folder);
  const auto beside = testing::run_program(exe, {"demo", "-o", out});
  EXPECT_EQ(beside.exit_code, 0) << beside.err;
  EXPECT_TRUE(fs::exists(out));
  fs::remove_all(root);
}

}  // namespace
}  // namespace dyncomic
