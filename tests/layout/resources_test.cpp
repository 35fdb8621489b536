#include "dyncomic/layout/resources.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "dyncomic/common/error.h"

namespace dyncomic {
namespace {

namespace fs = std::filesystem;

TEST(Resources, ShippedNames) {
  EXPECT_EQ(shipped_names("layouts"),
            (std::vector<std::string>{"a4-storyboard", "comic-book", "figure-strip",
                                      "letter-landscape"}));
  const auto templates = shipped_names("templates");
  for (const char* name : {"blueprint", "classic", "paper"})
    EXPECT_NE(std::find(templates.begin(), templates.end(), name), templates.end()) << name;
}

TEST(Resources, UnknownNameListsShipped) {
  try {
    load_layout("a5-booklet");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "a5-booklet: no such layout (shipped: a4-storyboard, comic-book, figure-strip, "
                 "letter-landscape; or give the path of an XML file)");
  }
  EXPECT_THROW(load_template("nope"), InputError);
}

TEST(Resources, PathsAreFiles) {
  const fs::path file = find_data_file("layouts/figure-strip.xml");
  ASSERT_FALSE(file.empty());
  EXPECT_EQ(load_layout(file.string()).name, "figure-strip");
  // A missing file given by path names the path.
  try {
    load_layout("missing/layout.xml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, "missing/layout.xml");
  }
}

// $DYNCOMIC_DATA_DIR is searched before the source tree.
TEST(Resources, DataDirOverride) {
  const fs::path dir = fs::temp_directory_path() / "dyncomic-data-dir-test";
  fs::create_directories(dir / "layouts");
  std::ofstream(dir / "layouts" / "studio.xml")
      << R"(<layout name="studio"><page size="A3"/></layout>)";
  ::setenv("DYNCOMIC_DATA_DIR", dir.c_str(), 1);
  EXPECT_EQ(load_layout("studio").name, "studio");
  EXPECT_EQ(load_layout("a4-storyboard").name, "a4-storyboard");  // still found in the source tree
  ::unsetenv("DYNCOMIC_DATA_DIR");
  EXPECT_THROW(load_layout("studio"), InputError);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace dyncomic
