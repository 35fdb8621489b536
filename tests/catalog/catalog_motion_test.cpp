// A catalog's motions: the tree read back from its JSON plans as the tree
// built, the cache keyed by content and never trusted when damaged, the pool
// giving the same motions for any number of workers.
#include "dyncomic/catalog/catalog_motion.h"

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include <gtest/gtest.h>

#include "dyncomic/catalog/tree_cache.h"
#include "dyncomic/compose/page_planner.h"
#include "dyncomic/layout/resources.h"
#include "dyncomic/snapshot/body_analysis.h"
#include "dyncomic/snapshot/scene_json.h"
#include "dyncomic/tree/tree_builder.h"

#include "support/shared_data.h"

namespace dyncomic {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() /
                       ("dyncomic-catalog-motion-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

PageGeometry rows_geometry() {
  return motion_rows_geometry(load_layout("a4-catalog", testing::project_data_dirs()).geometry, 1);
}

TEST(TreeFromJson, PlansAsTheTreeBuilt) {
  const std::string path = testing::example_motion().string();
  const Poses poses = load_motion(path).poses;
  const BodyAnalysis body = analyze_body(poses);
  const SnapshotTree tree = build_snapshot_tree(poses, body);
  const TreeWithScenes read = tree_from_json(nlohmann::json::parse(build_tree_json(path, {})));
  ASSERT_EQ(read.tree.nodes.size(), tree.nodes.size());
  ASSERT_EQ(read.scenes.size(), tree.nodes.size());
  EXPECT_EQ(read.tree.key_frame_pool, tree.key_frame_pool);
  const PlanRequest fit{.mode = PlanRequest::Mode::kFit};
  EXPECT_EQ(page_layout_json(plan_pages(read.tree, rows_geometry(), fit)),
            page_layout_json(plan_pages(tree, rows_geometry(), fit)));
  // What is not a tree is refused, naming the field.
  nlohmann::json broken = nlohmann::json::parse(build_tree_json(path, {}));
  broken["nodes"][0]["last"] = 1 << 30;
  EXPECT_THROW(tree_from_json(broken), RequestError);
  broken = nlohmann::json::parse(build_tree_json(path, {}));
  broken["nodes"].back()["children"] = {0, 0};
  EXPECT_THROW(tree_from_json(broken), RequestError);
  EXPECT_THROW(tree_from_json(nlohmann::json::array()), RequestError);
}

TEST(TreeCache, KeyedByContentOptionsAndNeverTrustedWhenDamaged) {
  const std::string bytes = "HIERARCHY\nROOT Hips\n";
  const std::string key = tree_cache_key(bytes, {});
  EXPECT_EQ(key.size(), 32u);
  EXPECT_EQ(key, tree_cache_key(bytes, {}));
  EXPECT_NE(key, tree_cache_key(bytes + " ", {}));
  LoadOptions fps;
  fps.fps = 60;
  EXPECT_NE(key, tree_cache_key(bytes, fps));
  // Trees for pages that read right to left are others; left to right keeps its key.
  EXPECT_EQ(key, tree_cache_key(bytes, {}, false));
  EXPECT_NE(key, tree_cache_key(bytes, {}, true));

  const fs::path dir = temp_dir("cache");
  EXPECT_FALSE(read_tree_cache(dir, key));
  ASSERT_TRUE(write_tree_cache(dir / "made", key, tree_cache_entry(key, "a.bvh", "{\"x\": 1}")));
  const std::optional<nlohmann::json> read = read_tree_cache(dir / "made", key);
  ASSERT_TRUE(read);
  EXPECT_EQ((*read)["x"], 1);
  // Only the entry is left: the temporary file was renamed.
  EXPECT_EQ(std::distance(fs::directory_iterator(dir / "made"), fs::directory_iterator()), 1);
  // Another key's entry, a truncated one, another version's: none is trusted.
  const std::string other = tree_cache_key("other", {});
  fs::copy_file(tree_cache_path(dir / "made", key), tree_cache_path(dir / "made", other));
  EXPECT_FALSE(read_tree_cache(dir / "made", other));
  std::string text = tree_cache_entry(key, "a.bvh", "{\"x\": 1}");
  std::ofstream(tree_cache_path(dir / "made", key), std::ios::trunc)
      << text.substr(0, text.size() / 2);
  EXPECT_FALSE(read_tree_cache(dir / "made", key));
  text.replace(text.find("\"version\": \""), 12, "\"version\": \"0.0.0-");
  std::ofstream(tree_cache_path(dir / "made", key), std::ios::trunc) << text;
  EXPECT_FALSE(read_tree_cache(dir / "made", key));
  // A folder that cannot be made: the cache is only an aid.
  std::ofstream(dir / "file");
  EXPECT_FALSE(write_tree_cache(dir / "file" / "sub", key, "{}"));
  fs::remove_all(dir);
}

// A motion's drawn rows: keyed by its tree's key and what else they depend
// on; an entry is its facts and drawing whole, of its key and version, or
// nothing.
TEST(TreeCache, RowsEntriesAreWholeOrNothing) {
  const std::string tree_key = tree_cache_key("HIERARCHY\nROOT Hips\n", {});
  const std::string key = rows_cache_key(tree_key, "look=1;geometry=2");
  EXPECT_EQ(key.size(), 32u);
  EXPECT_NE(key, rows_cache_key(tree_key, "look=1;geometry=3"));
  EXPECT_NE(key, rows_cache_key(tree_cache_key("other", {}), "look=1;geometry=2"));
  EXPECT_EQ(rows_cache_path("dir", key), fs::path("dir") / (key + ".pdf"));

  const fs::path dir = temp_dir("rows");
  EXPECT_FALSE(read_rows_cache(dir, key));
  const RowsCacheEntry entry{"{\"frame_count\": 3}", "%PDF-1.5\n\x01\n\nbinary\n%%EOF\n"};
  ASSERT_TRUE(write_rows_cache(dir, key, entry));
  const std::optional<RowsCacheEntry> read = read_rows_cache(dir, key);
  ASSERT_TRUE(read);
  EXPECT_EQ(read->facts, entry.facts);
  EXPECT_EQ(read->pdf, entry.pdf);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
  const std::string other = rows_cache_key(tree_key, "look=2");
  fs::copy_file(rows_cache_path(dir, key), rows_cache_path(dir, other));
  EXPECT_FALSE(read_rows_cache(dir, other));  // another key inside
  std::string bytes = rows_cache_entry(key, entry);
  std::ofstream(rows_cache_path(dir, key), std::ios::trunc | std::ios::binary)
      << bytes.substr(0, bytes.size() - 1);
  EXPECT_FALSE(read_rows_cache(dir, key));  // cut short
  bytes[bytes.size() - 3] = 'X';
  std::ofstream(rows_cache_path(dir, key), std::ios::trunc | std::ios::binary) << bytes;
  EXPECT_FALSE(read_rows_cache(dir, key));  // a byte changed
  fs::remove_all(dir);
}

// Temporaries older than the limit are swept; younger ones (a live writer,
// maybe on another machine) and everything else stay.
TEST(TreeCache, SweepsOnlyStaleTemporaries) {
  const fs::path dir = temp_dir("sweep");
  const auto now = fs::file_time_type::clock::now();
  for (const char* name : {".a.1.2.0.tmp", ".b.1.2.1.tmp", "c.json", "d.tmp", ".e.json"})
    std::ofstream(dir / name) << "x";
  fs::last_write_time(dir / ".a.1.2.0.tmp",
                      now - kStaleCacheTemporaryAge - std::chrono::minutes(1));
  fs::last_write_time(dir / "d.tmp", now - std::chrono::hours(5));
  fs::last_write_time(dir / ".e.json", now - std::chrono::hours(5));
  EXPECT_EQ(remove_stale_cache_temporaries(dir, now), 1);
  EXPECT_FALSE(fs::exists(dir / ".a.1.2.0.tmp"));
  for (const char* name : {".b.1.2.1.tmp", "c.json", "d.tmp", ".e.json"})
    EXPECT_TRUE(fs::exists(dir / name)) << name;
  EXPECT_EQ(remove_stale_cache_temporaries(dir / "no-such-folder", now), 0);
  fs::remove_all(dir);
}

TEST(BuildCatalogMotions, AnyWorkersAndTheCacheGiveTheSameMotions) {
  DYNCOMIC_REQUIRE_SHARED_DATA();
  std::vector<CatalogEntry> entries;
  const auto entry = [](const std::string& path) {
    CatalogEntry e;
    e.path = path;
    e.name = fs::path(path).stem().string();
    return e;
  };
  for (const fs::path& file : testing::shared_bvh_files("cmu-cc")) entries.push_back(entry(file));
  entries.push_back(entry("/no/such/motion.bvh"));
  ASSERT_EQ(entries.size(), 6u);
  const fs::path dir = temp_dir("pool");
  CatalogBuildOptions options;
  options.rows_geometry = rows_geometry();
  const auto digest = [](const CatalogBuild& build) {
    std::string text;
    for (const CatalogMotion& motion : build.motions)
      text += motion.entry.path + page_layout_json(motion.plan) +
              std::to_string(motion.scenes.size()) + "\n";
    for (const CatalogFailure& failure : build.failures) text += failure.message + "\n";
    return text;
  };
  int calls = 0;
  CatalogProgress last;
  options.threads = 1;
  const CatalogBuild serial =
      build_catalog_motions(entries, options, [&](const CatalogProgress& p) {
        ++calls;
        EXPECT_EQ(p.total, 6);
        EXPECT_GE(p.done, last.done);
        last = p;
      });
  // The start, then as motions finish (several at once when they finish together).
  EXPECT_GE(calls, 2);
  EXPECT_EQ(last.done, 6);
  EXPECT_EQ(last.failed, 1);
  ASSERT_EQ(serial.motions.size(), 5u);
  ASSERT_EQ(serial.failures.size(), 1u);
  EXPECT_EQ(serial.failures[0].message.rfind("/no/such/motion.bvh", 0), 0u);
  for (const CatalogMotion& motion : serial.motions) {
    std::size_t panels = 0;
    int next = 0;
    for (const RowLayout& row : motion.plan.pages.at(0).rows)
      for (const PanelPlacement& panel : row.panels) {
        EXPECT_EQ(panel.frames.first, next);
        next = panel.frames.last + 1;
        ++panels;
      }
    EXPECT_EQ(next, motion.frame_count);
    EXPECT_EQ(motion.scenes.size(), panels);
  }
  options.threads = 3;
  EXPECT_EQ(digest(build_catalog_motions(entries, options)), digest(serial));
  options.cache = dir;
  options.threads = 2;
  const CatalogBuild cold = build_catalog_motions(entries, options);
  const CatalogBuild warm = build_catalog_motions(entries, options);
  EXPECT_EQ(digest(cold), digest(serial));
  EXPECT_EQ(digest(warm), digest(serial));
  for (const CatalogMotion& motion : warm.motions) EXPECT_TRUE(motion.from_cache);
  options.strict = true;
  const CatalogBuild strict = build_catalog_motions(entries, options);
  EXPECT_EQ(strict.failures.size(), 1u);
  fs::remove_all(dir);
}

// A catalog whose rows read right to left shows its snapshots' travel
// right to left, as a comic on such pages does: its trees are built so, and
// cached apart from the left-to-right ones.
TEST(BuildCatalogMotions, RowsThatReadRightToLeftGetTheirOwnTrees) {
  const std::string path = testing::example_motion().string();
  CatalogEntry entry;
  entry.path = path;
  entry.name = "walk_and_wave";
  PageGeometry right_to_left = rows_geometry();
  right_to_left.right_to_left = true;
  const auto pictures = [](const CatalogMotion& motion) {
    std::string text = page_layout_json(motion.plan);
    for (const Scene2D& scene : motion.scenes) text += scene_json(scene, {}).dump();
    return text;
  };
  const std::string expected = pictures(
      catalog_motion(entry, nlohmann::json::parse(build_tree_json(path, {}, true)), right_to_left));
  // The walk along a curve turns its views round where travel reads the other way.
  ASSERT_NE(expected, pictures(catalog_motion(
                          entry, nlohmann::json::parse(build_tree_json(path, {})), right_to_left)));

  const fs::path dir = temp_dir("right-to-left");
  CatalogBuildOptions options;
  options.cache = dir;
  options.rows_geometry = rows_geometry();
  ASSERT_EQ(build_catalog_motions({&entry, 1}, options).motions.size(), 1u);  // fills the cache
  options.rows_geometry = right_to_left;
  for (const bool from_cache : {false, true}) {
    const CatalogBuild build = build_catalog_motions({&entry, 1}, options);
    ASSERT_EQ(build.motions.size(), 1u);
    EXPECT_EQ(build.motions[0].from_cache, from_cache);
    EXPECT_EQ(pictures(build.motions[0]), expected);
  }
  options.cache.reset();
  EXPECT_EQ(pictures(build_catalog_motions({&entry, 1}, options).motions.at(0)), expected);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace dyncomic
