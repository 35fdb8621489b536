#include "dyncomic/explore/catalog_page.h"

#include <nlohmann/json.hpp>

#include "dyncomic/compose/complexity_cuts.h"
#include "dyncomic/explore/page_assets.h"
#include "dyncomic/explore/page_data.h"

namespace dyncomic {
namespace {

using Json = nlohmann::ordered_json;

// What the page's rows show and its filter searches, without their trees.
Json row_json(const CatalogPageRow& row) {
  Json columns = Json::array();
  for (const auto& [name, value] : row.columns) columns.push_back(Json{name, value});
  return Json{{"title", row.title},
              {"path", row.path},
              {"description", row.description},
              {"tags", row.tags},
              {"columns", std::move(columns)},
              {"section", row.section},
              {"frame_count", row.frame_count},
              {"frame_time", row.frame_time}};
}

}  // namespace

std::string catalog_tree_data(const SnapshotTree& tree, std::span<const Scene2D> scenes,
                              const Cut& first_view) {
  return embedded_json(Json{{"frame_count", tree.frame_count},
                            {"frame_time", tree.frame_time},
                            {"root", tree.root},
                            {"order", expansion_order(tree)},
                            {"first_view", first_view.nodes},
                            {"nodes", tree_nodes_json(tree, scenes)}});
}

std::string catalog_html(std::span<const CatalogPageRow> rows, const ComicTemplate& look,
                         const CatalogPageRequest& request) {
  Json motions = Json::array();
  for (const CatalogPageRow& row : rows) motions.push_back(row_json(row));
  const std::string data = embedded_json(Json{{"format", 1},
                                              {"title", request.title},
                                              {"rows", row_rules_json()},
                                              {"look", look_json(look)},
                                              {"motions", std::move(motions)},
                                              {"not_included", request.not_included}});
  std::string trees;
  std::size_t size = 0;
  for (const CatalogPageRow& row : rows) size += row.tree_data.size() + 64;
  trees.reserve(size);
  // One element per row, in order; the text is script-safe JSON already.
  for (const CatalogPageRow& row : rows) {
    trees += "<script type=\"application/json\" class=\"dyncomic-row\">";
    trees += row.tree_data;
    trees += "</script>\n";
  }
  const std::string title = html_escaped(request.title);
  const std::string script =
      std::string(page_draw_script()) + "\n" + std::string(catalog_page_script());
  const std::pair<std::string_view, std::string_view> texts[] = {{"@TITLE@", title},
                                                                 {"@STYLE@", catalog_page_style()},
                                                                 {"@SCRIPT@", script},
                                                                 {"@DATA@", data},
                                                                 {"@ROWS@", trees}};
  return filled_template(catalog_page_template(), texts);
}

}  // namespace dyncomic
