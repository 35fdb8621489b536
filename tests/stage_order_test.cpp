// The stages of src/ depend on each other in one direction, as the data
// flows (docs/architecture.md): read from the #include lines of every file,
// no stage includes a header of a stage above it, and each may include
// only the stages it is drawn with.
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "support/shared_data.h"

namespace dyncomic {
namespace {

namespace fs = std::filesystem;

// Each stage and the stages below it that it may include (its own headers
// always). The render stage draws a finished document: it includes no
// stage that plans (compose/, tree/) or reads motion (motion/).
const std::map<std::string, std::set<std::string>>& stage_order() {
  static const std::map<std::string, std::set<std::string>> order{
      {"common", {}},
      {"page", {"common"}},
      {"layout", {"common", "page"}},
      {"motion", {"common"}},
      {"snapshot", {"common", "motion"}},
      {"tree", {"common", "motion", "snapshot"}},
      {"compose", {"common", "page", "motion", "snapshot", "tree"}},
      {"notes", {"common"}},
      {"document", {"common", "page", "layout", "notes", "motion", "snapshot", "tree", "compose"}},
      {"catalog",
       {"common", "page", "layout", "notes", "motion", "snapshot", "tree", "compose", "document"}},
      {"render", {"common", "page", "layout", "snapshot", "document"}},
      {"explore", {"common", "page", "layout", "motion", "snapshot", "tree", "compose"}},
      {"cli",
       {"common", "page", "layout", "notes", "motion", "snapshot", "tree", "compose", "document",
        "catalog", "render", "explore"}},
  };
  return order;
}

fs::path src_dir() { return testing::project_data_dirs().front() / "src"; }

TEST(StageOrder, EveryFolderOfSrcIsAStage) {
  int stages = 0;
  for (const auto& entry : fs::directory_iterator(src_dir())) {
    if (!entry.is_directory()) continue;
    ++stages;
    EXPECT_TRUE(stage_order().contains(entry.path().filename().string()))
        << entry.path() << " is no stage of the order: place it in stage_order()";
  }
  EXPECT_EQ(stages, static_cast<int>(stage_order().size()));
}

TEST(StageOrder, NoStageIncludesAStageAboveIt) {
  const std::regex project_include(R"(^\s*#\s*include\s*"([^"]+)\")");
  const std::regex stage_header(R"(^dyncomic/([a-z_]+)/[^/]+\.h$)");
  int includes = 0;
  for (const auto& [stage, allowed] : stage_order()) {
    for (const auto& entry : fs::recursive_directory_iterator(src_dir() / stage)) {
      const std::string extension = entry.path().extension().string();
      if (!entry.is_regular_file() || (extension != ".h" && extension != ".cpp")) continue;
      std::ifstream file(entry.path());
      std::string line;
      for (int number = 1; std::getline(file, line); ++number) {
        std::smatch include;
        if (!std::regex_search(line, include, project_include)) continue;
        const std::string header = include[1];
        const std::string where =
            fs::relative(entry.path(), src_dir()).string() + ":" + std::to_string(number);
        std::smatch to;
        // Project headers by their prefix only, as an installed copy is included.
        ASSERT_TRUE(std::regex_match(header, to, stage_header))
            << where << ": \"" << header << "\" is not a dyncomic/<stage>/ header";
        ++includes;
        const std::string target = to[1];
        EXPECT_TRUE(target == stage || allowed.contains(target))
            << where << ": " << stage << "/ includes " << header << ", a stage above it";
      }
    }
  }
  EXPECT_GT(includes, 200);
}

}  // namespace
}  // namespace dyncomic
