#include "dyncomic/layout/resources.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "dyncomic/common/error.h"

#include "support/shared_data.h"

namespace dyncomic {
namespace {

namespace fs = std::filesystem;

TEST(Resources, ShippedNames) {
  EXPECT_EQ(shipped_names(testing::project_data_dirs(), "layouts"),
            (std::vector<std::string>{"a4-catalog", "a4-storyboard", "comic-book", "figure-strip",
                                      "letter-catalog", "letter-landscape", "manga"}));
  const auto templates = shipped_names(testing::project_data_dirs(), "templates");
  for (const char* name : {"blueprint", "classic", "paper"})
    EXPECT_NE(std::find(templates.begin(), templates.end(), name), templates.end()) << name;
}

TEST(Resources, UnknownNameListsShipped) {
  try {
    load_layout("a5-booklet", testing::project_data_dirs());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(
        e.what(),
        "a5-booklet: no such layout (shipped: a4-catalog, a4-storyboard, comic-book, "
        "figure-strip, letter-catalog, letter-landscape, manga; or give the path of an XML "
        "file)");
  }
  EXPECT_THROW(load_template("nope", testing::project_data_dirs()), InputError);
}

TEST(Resources, PathsAreFiles) {
  const fs::path file = find_data_file(testing::project_data_dirs(), "layouts/figure-strip.xml");
  ASSERT_FALSE(file.empty());
  EXPECT_EQ(load_layout(file.string(), testing::project_data_dirs()).name, "figure-strip");
  // A missing file given by path names the path.
  try {
    load_layout("missing/layout.xml", testing::project_data_dirs());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, "missing/layout.xml");
  }
}

// The data folders are searched in the order given, the first holding a
// name winning; the library reads no environment to find them.
TEST(Resources, DataFoldersInOrder) {
  const fs::path dir = fs::temp_directory_path() / "dyncomic-data-dir-test";
  fs::create_directories(dir / "layouts");
  std::ofstream(dir / "layouts" / "studio.xml")
      << R"(<layout name="studio"><page size="A3"/></layout>)";
  std::ofstream(dir / "layouts" / "a4-storyboard.xml")
      << R"(<layout name="studio-a4"><page size="A4"/></layout>)";
  DataDirs dirs{dir};
  dirs.insert(dirs.end(), testing::project_data_dirs().begin(), testing::project_data_dirs().end());
  EXPECT_EQ(load_layout("studio", dirs).name, "studio");
  EXPECT_EQ(load_layout("a4-storyboard", dirs).name, "studio-a4");  // the first folder wins
  EXPECT_EQ(load_layout("letter-landscape", dirs).name, "letter-landscape");  // the next one
  EXPECT_EQ(shipped_names(dirs, "layouts").front(), "a4-catalog");
  ::setenv("DYNCOMIC_DATA_DIR", dir.c_str(), 1);
  EXPECT_THROW(load_layout("studio", testing::project_data_dirs()), InputError);
  ::unsetenv("DYNCOMIC_DATA_DIR");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace dyncomic
