// The catalog page: a motion library as one self-contained HTML file, a
// motion per row as in the paper's motion database browser (§6.1), each
// row's comic lengthened and shortened by combining complexity, a filter
// box over the titles, descriptions and tags, and only the rows in view
// drawn. docs/catalog.md and docs/explorer.md describe the page and its
// script API. Its rows come from the catalog stage's build (the CLI joins
// the two); each row's tree is embedded as catalog_tree_data wrote it.
#pragma once

#include <span>
#include <string>
#include <utility>
#include <vector>

#include "dyncomic/compose/cut.h"
#include "dyncomic/layout/comic_template.h"
#include "dyncomic/snapshot/scene2d.h"
#include "dyncomic/tree/snapshot_tree.h"

namespace dyncomic {

// The JSON text of one row's tree (docs/catalog.md, "The page"):
// frame_count, frame_time, root, the order of §6.1's expansions, the first
// view (the node indices of `first_view`) and every node as the explorer
// embeds it (tree_nodes_json), scenes[i] being node i's picture. Made on the
// catalog's workers, so only this text of a motion is kept.
std::string catalog_tree_data(const SnapshotTree& tree, std::span<const Scene2D> scenes,
                              const Cut& first_view);

// One motion of the page, in the page's order.
struct CatalogPageRow {
  std::string path, title, description, tags;
  std::vector<std::pair<std::string, std::string>> columns;  // the manifest's other columns
  std::string section;                                       // "" without sections
  int frame_count = 0;
  double frame_time = 0;
  std::string tree_data;  // catalog_tree_data's text
};

struct CatalogPageRequest {
  std::string title;  // the page's heading and <title>; any text (it is escaped)
  // The motions left out, each its one-line message ("file:line: message").
  std::vector<std::string> not_included;
};

// The whole page: the HTML template of src/explore/page/ with its style,
// script (the pages' shared drawing, then the catalog's), the page's data
// and one <script type="application/json"> per row, read only when its row
// is first drawn.
std::string catalog_html(std::span<const CatalogPageRow> rows, const ComicTemplate& look,
                         const CatalogPageRequest& request);

}  // namespace dyncomic
