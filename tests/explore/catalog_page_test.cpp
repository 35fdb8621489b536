#include "dyncomic/explore/catalog_page.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "dyncomic/compose/complexity_cuts.h"
#include "dyncomic/layout/resources.h"
#include "dyncomic/snapshot/snapshot_builder.h"

#include "support/example_tree.h"

namespace dyncomic {
namespace {

using testing::example_tree;

std::vector<Scene2D> example_scenes() {
  const auto& e = example_tree();
  std::vector<Scene2D> scenes;
  for (const SnapshotNode& node : e.tree.nodes)
    scenes.push_back(make_scene(e.poses, e.body.body, node.snapshot));
  return scenes;
}

CatalogPageRow example_row(std::string title) {
  const auto& e = example_tree();
  CatalogPageRow row;
  row.path = "examples/walk_and_wave.bvh";
  row.title = std::move(title);
  row.description = "a walk, then a wave";
  row.tags = "walk wave";
  row.columns = {{"actor", "A"}};
  row.frame_count = e.tree.frame_count;
  row.frame_time = e.tree.frame_time;
  row.tree_data = catalog_tree_data(e.tree, example_scenes(), cut_with_panels(e.tree, 3));
  return row;
}

// The text of the n-th element of class dyncomic-row.
std::string row_text(const std::string& html, int n) {
  const std::string open = "<script type=\"application/json\" class=\"dyncomic-row\">";
  std::size_t at = 0;
  for (int i = 0; i <= n; ++i) {
    at = html.find(open, at);
    if (at == std::string::npos) return "";
    at += open.size();
  }
  return html.substr(at, html.find("</script>", at) - at);
}

TEST(CatalogPage, EachRowHoldsItsWholeTreeTheOrderAndTheFirstView) {
  const auto& e = example_tree();
  const nlohmann::json data = nlohmann::json::parse(
      catalog_tree_data(e.tree, example_scenes(), cut_with_panels(e.tree, 3)));
  EXPECT_EQ(data["nodes"].size(), e.tree.nodes.size());
  EXPECT_EQ(data["order"].get<std::vector<int>>(), expansion_order(e.tree));
  EXPECT_EQ(data["first_view"].get<std::vector<int>>(), cut_with_panels(e.tree, 3).nodes);
  EXPECT_EQ(data["root"], e.tree.root);
  EXPECT_EQ(data["frame_count"], e.tree.frame_count);
  for (std::size_t i = 0; i < e.tree.nodes.size(); ++i) {
    EXPECT_EQ(data["nodes"][i]["f"], e.tree.nodes[i].snapshot.range.first);
    EXPECT_EQ(data["nodes"][i]["l"], e.tree.nodes[i].snapshot.range.last);
    EXPECT_GT(data["nodes"][i]["s"]["w"].get<int>(), 0);
  }
}

TEST(CatalogPage, OneDataElementPerRowAndTextStaysText) {
  const std::string hostile =
      "<img src=x onerror=alert(1)></script><script>alert(2)</script>@ROWS@";
  const CatalogPageRow rows[] = {example_row(hostile), example_row("second")};
  CatalogPageRequest request;
  request.title = hostile;
  request.not_included = {"bad.bvh:3: " + hostile};
  const std::string html =
      catalog_html(rows, load_template("classic", testing::project_data_dirs()), request);
  EXPECT_EQ(html.find("<img"), std::string::npos);
  EXPECT_EQ(html.find("alert(2)</script>"), std::string::npos);
  EXPECT_NE(html.find("&lt;img src=x onerror=alert(1)&gt;"), std::string::npos);
  // The page's data, two rows and the script: four elements, none ended early.
  std::size_t scripts = 0;
  for (std::size_t at = html.find("</script>"); at != std::string::npos;
       at = html.find("</script>", at + 1))
    ++scripts;
  EXPECT_EQ(scripts, 4u);
  EXPECT_EQ(nlohmann::json::parse(row_text(html, 1)), nlohmann::json::parse(rows[1].tree_data));
  EXPECT_TRUE(row_text(html, 2).empty());
  const std::string open = "<script id=\"dyncomic-data\" type=\"application/json\">";
  const std::size_t at = html.find(open) + open.size();
  const nlohmann::json data =
      nlohmann::json::parse(html.substr(at, html.find("</script>", at) - at));
  ASSERT_EQ(data["motions"].size(), 2u);
  EXPECT_EQ(data["motions"][0]["title"], hostile);
  EXPECT_EQ(data["motions"][1]["tags"], "walk wave");
  EXPECT_EQ(data["motions"][1]["columns"][0][1], "A");
  EXPECT_EQ(data["not_included"][0], "bad.bvh:3: " + hostile);
  // No address of anything outside the file.
  EXPECT_EQ(html.find("https://"), std::string::npos);
  EXPECT_EQ(html.find("src=\"http"), std::string::npos);
}

}  // namespace
}  // namespace dyncomic
