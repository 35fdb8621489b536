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
// The two executables as installed: bin/dyncomic, and dyncomic-full where
// the front looks for it (cli/hand_over.h).
fs::path install_copy(const fs::path& root) {
  fs::create_directories(root / "bin");
  fs::copy_file(DYNCOMIC_EXE, root / "bin/dyncomic");
  const fs::path full =
      (root / "bin" / DYNCOMIC_FULL_FROM_BIN / "dyncomic-full").lexically_normal();
  fs::create_directories(full.parent_path());
  fs::copy_file(DYNCOMIC_FULL_EXE, full);
  return full;
}

// The project's data where an installed copy under `root` looks for it.
void link_data(const fs::path& root) {
  const fs::path data = root / "share/dyncomic";
  fs::create_directories(data);
  const fs::path source = testing::project_data_dirs().front();
  for (const char* folder : {"layouts", "templates", "fonts", "examples"})
    fs::create_directory_symlink(source / folder, data / folder);
}

TEST(Packaging, ACopiedBinaryFindsItsDataBesideItselfOnly) {
  const fs::path root =
      fs::temp_directory_path() / ("dyncomic-copied-" + std::to_string(::getpid()));
  fs::remove_all(root);
  install_copy(root);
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

  link_data(root);
  const auto beside = testing::run_program(exe, {"demo", "-o", out});
  EXPECT_EQ(beside.exit_code, 0) << beside.err;
  EXPECT_TRUE(fs::exists(out));
  fs::remove_all(root);
}

// The front runs the reading commands alone and hands the rest to
// dyncomic-full; without it, those say so and write nothing.
TEST(Packaging, TheFrontHandsDrawingAndSceneFilesToTheWholeCommand) {
  const fs::path root =
      fs::temp_directory_path() / ("dyncomic-front-" + std::to_string(::getpid()));
  fs::remove_all(root);
  const fs::path full = install_copy(root);
  link_data(root);
  const std::string exe = (root / "bin/dyncomic").string();
  const std::string motion = testing::example_motion().string();
  const std::string out = (root / "comic.pdf").string();
  EXPECT_EQ(testing::run_program(exe, {"comic", motion, "-o", out}).exit_code, 0);
  EXPECT_TRUE(fs::exists(out));
  const auto version = testing::run_program(exe, {"--version"});
  EXPECT_EQ(version.out, testing::run_program(DYNCOMIC_FULL_EXE, {"--version"}).out);

  fs::remove(full);
  fs::remove(out);
  const auto info = testing::run_program(exe, {"info", motion});
  EXPECT_EQ(info.exit_code, 0) << info.err;
  EXPECT_NE(info.out.find("format      BVH"), std::string::npos) << info.out;
  for (const std::vector<std::string>& args : {std::vector<std::string>{"comic", motion, "-o", out},
                                               {"--help"},
                                               {"info", motion, "--input-format", "fbx"}}) {
    const auto handed = testing::run_program(exe, args);
    EXPECT_EQ(handed.exit_code, 1);
    EXPECT_TRUE(handed.err.starts_with("dyncomic: cannot run dyncomic-full")) << handed.err;
    EXPECT_EQ(handed.err.find('\n'), handed.err.size() - 1) << handed.err;  // one line
  }
  EXPECT_FALSE(fs::exists(out));
  fs::remove_all(root);
}

}  // namespace
}  // namespace dyncomic
