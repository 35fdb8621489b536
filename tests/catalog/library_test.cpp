// The motions of a library: folders collected in natural order, sidecar
// annotations left out, manifests read with located errors.
#include "dyncomic/catalog/library.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include <gtest/gtest.h>

#include "support/shared_data.h"

namespace dyncomic {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("dyncomic-library-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(NaturalOrder, NumbersCompareAsNumbers) {
  EXPECT_TRUE(natural_less("walk_2", "walk_10"));
  EXPECT_FALSE(natural_less("walk_10", "walk_2"));
  EXPECT_TRUE(natural_less("a/b", "a/c"));
  EXPECT_TRUE(natural_less("Run", "walk"));  // case folded
  EXPECT_TRUE(natural_less("take_007", "take_8"));
  EXPECT_TRUE(natural_less("x", "x1"));
  EXPECT_FALSE(natural_less("same", "same"));
  // Total: exactly one of a < b, b < a for different texts.
  EXPECT_NE(natural_less("A", "a"), natural_less("a", "A"));
  EXPECT_NE(natural_less("01", "1"), natural_less("1", "01"));
}

// bandai-1 holds 174 BVH files, each with a .json annotation beside it.
TEST(CollectMotionFiles, AFolderGivesItsMotionsOnceInNaturalOrder) {
  DYNCOMIC_REQUIRE_SHARED_DATA();
  const std::string folder = (testing::shared_data_dir() / "bandai-1").string();
  const std::vector<CatalogEntry> entries = collect_motion_files(std::vector{folder});
  ASSERT_EQ(entries.size(), 174u);
  for (const CatalogEntry& entry : entries) {
    EXPECT_EQ(fs::path(entry.path).extension(), ".bvh") << entry.path;
    EXPECT_EQ(entry.folder, "bandai-1/data");
  }
  EXPECT_TRUE(std::is_sorted(
      entries.begin(), entries.end(),
      [](const CatalogEntry& a, const CatalogEntry& b) { return natural_less(a.name, b.name); }));
}

TEST(CollectMotionFiles, FilesAsNamedFoldersRecursively) {
  const fs::path dir = temp_dir("collect");
  fs::create_directories(dir / "lib/b");
  std::ofstream(dir / "lib/take_10.bvh");
  std::ofstream(dir / "lib/take_9.BVH");
  std::ofstream(dir / "lib/b/poses.json") << "{\"frame_time\": 0.1, \"positions\": []}";
  std::ofstream(dir / "lib/b/labels.json") << "{\"content\": 6}";   // JSON, not poses
  std::ofstream(dir / "lib/take_9.json") << "{\"positions\": []}";  // the annotation of take_9
  std::ofstream(dir / "lib/b/walk.glb");
  std::ofstream(dir / "lib/notes.txt");
  std::ofstream(dir / "clip.txt");
  const std::vector<std::string> paths = {(dir / "clip.txt").string(), (dir / "lib").string()};
  const std::vector<CatalogEntry> entries = collect_motion_files(paths);
  std::vector<std::string> names;
  for (const CatalogEntry& e : entries) names.push_back(e.folder + "|" + e.name);
  const std::string top = dir.filename().string();
  EXPECT_EQ(names, (std::vector<std::string>{top + "|clip", "lib/b|poses", "lib/b|walk",
                                             "lib|take_9", "lib|take_10"}));
  EXPECT_THROW(collect_motion_files(std::vector{(dir / "missing").string()}), InputError);
  fs::remove_all(dir);
}

std::string manifest_error(const std::string& text) {
  const fs::path dir = temp_dir("manifest-error");
  const std::string path = (dir / "m.csv").string();
  std::ofstream(path) << text;
  try {
    read_manifest(path);
  } catch (const InputError& e) {
    fs::remove_all(dir);
    return std::string(e.what()).substr(path.size());
  }
  fs::remove_all(dir);
  return "no error";
}

TEST(Manifest, ErrorsNameTheLine) {
  EXPECT_EQ(manifest_error("title,tags\nWalk,a\n"),
            ":1: the header row names no 'path' column (the motion files, relative to the "
            "manifest)");
  EXPECT_EQ(manifest_error("path,title\na.bvh,A\nb.bvh,B,extra\n"),
            ":3: has 3 fields; the header names 2 columns");
  EXPECT_EQ(manifest_error("path,title\na.bvh,A\n,B\n"), ":3: the path is empty");
  EXPECT_EQ(manifest_error("path,Path\n"), ":1: column 'path' named twice");
  EXPECT_EQ(manifest_error("path\n"), ":1: lists no motions: only a header row");
  EXPECT_EQ(manifest_error(""), ": is empty: no header row, no motions");
  EXPECT_NE(manifest_error("path,title\na.bvh,\"open\nb.bvh,B\n").find(":3: malformed CSV"),
            std::string::npos);
}

TEST(Manifest, ColumnsTitlesAndPathsRelativeToIt) {
  const fs::path dir = temp_dir("manifest");
  const std::string path = (dir / "m.csv").string();
  std::ofstream(path) << "\xEF\xBB\xBFPath, Title ,description,tags,Actor\n"
                      << "moves/walk_2.bvh,Walk,\"slow, then \"\"fast\"\"\",\"walk,loco\",Ann\n"
                      << "/abs/run.bvh,,\"two\nlines\",,\n";
  const std::vector<CatalogEntry> entries = read_manifest(path);
  ASSERT_EQ(entries.size(), 2u);
  EXPECT_EQ(entries[0].path, (dir / "moves/walk_2.bvh").string());
  EXPECT_EQ(entries[0].name, "walk_2");
  EXPECT_EQ(entries[0].folder, "moves");
  EXPECT_EQ(entries[0].title, "Walk");
  EXPECT_EQ(entries[0].description, "slow, then \"fast\"");
  EXPECT_EQ(entries[0].tags, "walk,loco");
  ASSERT_EQ(entries[0].columns.size(), 1u);
  EXPECT_EQ(entries[0].columns[0].first, "Actor");
  EXPECT_EQ(entries[0].columns[0].second, "Ann");
  EXPECT_EQ(entries[0].where.line, 2);
  EXPECT_EQ(entries[1].path, "/abs/run.bvh");
  EXPECT_EQ(entries[1].display_title(), "run");
  EXPECT_EQ(entries[1].description, "two\nlines");
  EXPECT_EQ(entries[1].where.line, 3);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace dyncomic
