// The motions of a catalog, each reduced to what its rows show: the
// full-frame comic that best fills K rows of the content width (§6.3's
// window, §6.1's motion database browser), built on a pool of threads.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "dyncomic/catalog/library.h"
#include "dyncomic/common/error.h"
#include "dyncomic/compose/page_layout.h"
#include "dyncomic/document/comic_document.h"
#include "dyncomic/motion/load.h"
#include "dyncomic/page/page_geometry.h"
#include "dyncomic/snapshot/scene2d.h"
#include "dyncomic/tree/snapshot_tree.h"

namespace dyncomic {

// A motion as its catalog rows show it. The plan is that of
// plan_pages(tree, motion_rows_geometry(...), kFit): one page of K rows,
// rows at y from the geometry's top margin; scenes[i] is the picture of the
// i-th panel in reading order.
struct CatalogMotion {
  CatalogEntry entry;
  int frame_count = 0;
  double frame_time = 0;
  PageLayout plan;
  // The pictures of the plan's panels; empty once drawn (rows_pdf).
  std::vector<Scene2D> scenes;
  // Its rows as drawn (CatalogBuildOptions::rows_drawing): a one-page PDF
  // of rows_drawing_box(rows geometry) with the plan's panels; else empty.
  std::string rows_pdf;
  bool from_cache = false;  // its tree (or its drawn rows) came from the cache
  // Its drawn rows came from the cache, with its plan: its tree was not read.
  bool rows_from_cache = false;
  // What CatalogBuildOptions::page_data made of the whole tree (the catalog
  // page's row, e.g.); empty without it.
  std::string page_data;

  double duration() const { return frame_count * frame_time; }
};

// A motion left out, and why: the one-line message of its error
// ("file:line: message").
struct CatalogFailure {
  CatalogEntry entry;
  std::string message;
};

// The window of a motion's rows on a page of `page`: its content width,
// `rows` rows (rows_per_page) of the page's panel height and no header or
// footer, so that §6.3 (kFit) chooses the comic that fills them.
PageGeometry motion_rows_geometry(const PageGeometry& page, int rows);

// Room around a motion's rows in their drawing, for the panels' frames,
// whose strokes stand half their width outside the panels, points.
inline constexpr double kRowsDrawingMargin = 6;

// Where a motion's rows drawing lies on the page of `rows_geometry` (the
// plan's coordinates): the content area and kRowsDrawingMargin around it.
Rect rows_drawing_box(const PageGeometry& rows_geometry);

// Drawing each motion's rows on its worker (for a PDF book, whose drawing
// would otherwise be one thread's work after all the trees), and keeping
// the drawing in the cache beside the tree (tree_cache.h, rows_cache_key).
struct CatalogRowsDrawing {
  // What the drawing depends on besides the panels: the template's bytes,
  // say. Part of the drawing's cache key.
  std::string look;
  // The panels (the plan's rectangles) as a one-page PDF of `box` whose
  // subject is `subject` (render_panels_pdf). Called on the workers.
  std::function<std::string(std::span<const PanelContent> panels, const Rect& box,
                            const std::string& subject)>
      draw;
  // Whether a cache entry is such a drawing whole (is_panels_pdf); one that
  // is not is drawn again and overwritten. Called on the workers.
  std::function<bool(std::string_view pdf, const Rect& box, const std::string& subject)> check;
};

// The tree of a tree JSON object (tree/tree_json.h, with scenes) and, with
// `scenes`, the picture of every node, trajectories' joints numbered in the
// order their names first appear (joint_names). Throws RequestError
// ("tree") when it does not follow the schema: nodes out of order, children
// that are no nodes, frames outside the motion, a node without its scene.
struct TreeWithScenes {
  SnapshotTree tree;
  std::vector<Scene2D> scenes;
  std::vector<std::string> joint_names;
};
TreeWithScenes tree_from_json(const nlohmann::json& json, bool scenes = true);

// Made of a motion's whole tree and pictures and its kFit plan, on the
// worker, before all but the plan's pictures are freed: a front end's text
// of the tree (the catalog page's row data), kept as CatalogMotion::page_data.
using CatalogPageData = std::function<std::string(const TreeWithScenes&, const PageLayout& plan)>;

// Reads the motion at `path` (motion/load.h), builds its tree on this thread
// and every node's picture, as `dyncomic tree --json --scenes` writes them;
// for pages that read right to left (TreeOptions::right_to_left) when asked.
std::string build_tree_json(const std::string& path, const LoadOptions& options,
                            bool right_to_left = false);

// What the catalog keeps of a motion: its kFit plan on `rows_geometry` and
// the pictures of the plan's panels only (and `page_data`'s text, when given).
CatalogMotion catalog_motion(CatalogEntry entry, const nlohmann::json& tree_json,
                             const PageGeometry& rows_geometry,
                             const CatalogPageData& page_data = {});

struct CatalogBuildOptions {
  LoadOptions load;
  PageGeometry rows_geometry;  // motion_rows_geometry of the catalog's layout
  // The tree cache (tree_cache.h); nullopt: every tree is built, none is kept.
  std::optional<std::filesystem::path> cache;
  int threads = 1;      // workers; at least 1
  bool strict = false;  // stop at the first motion that cannot be read
  // The one line a failure's InputError becomes (CatalogFailure::message);
  // empty: its what(). A front end that names its own options for an
  // error's remedy_field() gives its wording here. Called on the workers.
  std::function<std::string(const InputError&)> describe_input_error{};
  // Each motion's CatalogMotion::page_data; none without it. Called on the workers.
  CatalogPageData page_data{};
  // Each motion's CatalogMotion::rows_pdf; none without it.
  std::optional<CatalogRowsDrawing> rows_drawing{};
};

// How far the build is, for a progress display. Called on the thread that
// called build_catalog_motions, once a motion is done (and once at the start).
struct CatalogProgress {
  int done = 0, total = 0, failed = 0, cached = 0;
  std::string current;  // the file just finished
};

struct CatalogBuild {
  std::vector<CatalogMotion> motions;    // in the order of the entries
  std::vector<CatalogFailure> failures;  // in the order of the entries
};

// Every entry's CatalogMotion: `threads` workers take the entries in order,
// each reads its motion and builds its tree single-threaded (or takes it from
// the cache, writing what it built) and, with rows_drawing, draws its rows
// (or takes them from the cache), keeping only its CatalogMotion. A motion
// that throws InputError or RequestError is a failure (with `strict`, no
// further motion is started and the failures hold only the first in entry
// order); std::bad_alloc is passed on. The result does not depend on the
// number of threads or the cache. The cache's stale temporaries
// (remove_stale_cache_temporaries) are removed before any motion is read.
CatalogBuild build_catalog_motions(
    std::span<const CatalogEntry> entries, const CatalogBuildOptions& options,
    const std::function<void(const CatalogProgress&)>& progress = {});

}  // namespace dyncomic
