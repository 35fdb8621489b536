#include "dyncomic/catalog/catalog_motion.h"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstdio>
#include <exception>
#include <map>
#include <mutex>
#include <thread>

#include "dyncomic/catalog/tree_cache.h"
#include "dyncomic/common/error.h"
#include "dyncomic/common/str_cat.h"
#include "dyncomic/compose/page_planner.h"
#include "dyncomic/snapshot/body_analysis.h"
#include "dyncomic/snapshot/scene_json.h"
#include "dyncomic/tree/tree_builder.h"
#include "dyncomic/tree/tree_json.h"

namespace dyncomic {
namespace fs = std::filesystem;

namespace {

[[noreturn]] void bad_tree(const std::string& message) { throw RequestError("tree", message); }

const nlohmann::json& member(const nlohmann::json& object, const char* name) {
  const auto it = object.find(name);
  if (it == object.end()) bad_tree(str_cat("no '", name, "'"));
  return *it;
}

int integer(const nlohmann::json& object, const char* name) {
  const nlohmann::json& value = member(object, name);
  if (!value.is_number_integer()) bad_tree(str_cat("'", name, "' is not an integer"));
  return value.get<int>();
}

double number(const nlohmann::json& value, const char* name) {
  if (!value.is_number()) bad_tree(str_cat("'", name, "' is not a number"));
  return value.get<double>();
}

}  // namespace

PageGeometry motion_rows_geometry(const PageGeometry& page, int rows) {
  PageGeometry g = page;
  g.header_height = g.footer_height = 0;
  g.caption_height = 0;
  g.panel_height_max = 0;
  g.rows_per_page = rows;
  g.height = g.margin_top + g.margin_bottom + rows * g.panel_height + (rows - 1) * g.row_gutter;
  return g;
}

Rect rows_drawing_box(const PageGeometry& rows_geometry) {
  return {rows_geometry.margin_left - kRowsDrawingMargin,
          rows_geometry.margin_top - kRowsDrawingMargin,
          rows_geometry.content_width() + 2 * kRowsDrawingMargin,
          rows_geometry.content_height() + 2 * kRowsDrawingMargin};
}

namespace {

// The picture of a node's JSON ("scene"), its trajectories' joints numbered by `joint_names`.
Scene2D node_scene(const nlohmann::json& scene, const std::vector<std::string>& joint_names) {
  try {
    return scene_from_json(scene, joint_names);
  } catch (const RequestError& error) {
    bad_tree(str_cat("a scene: ", error.message()));
  }
}

}  // namespace

TreeWithScenes tree_from_json(const nlohmann::json& json, bool scenes) {
  if (!json.is_object()) bad_tree("not an object");
  TreeWithScenes out;
  SnapshotTree& tree = out.tree;
  tree.frame_count = integer(json, "frame_count");
  tree.frame_time = number(member(json, "frame_time"), "frame_time");
  tree.root = integer(json, "root");
  const nlohmann::json& nodes = member(json, "nodes");
  if (!nodes.is_array() || nodes.empty()) bad_tree("'nodes' is not an array of nodes");
  if (tree.frame_count < 1) bad_tree("no frames");
  const int count = static_cast<int>(nodes.size());
  if (tree.root != count - 1) bad_tree("the root is not the last node");
  std::vector<std::string> joint_names;
  std::map<std::string, int> joint_index;
  std::vector<nlohmann::json const*> scene_json_of;
  for (int i = 0; i < count; ++i) {
    const nlohmann::json& n = nodes[static_cast<std::size_t>(i)];
    if (!n.is_object()) bad_tree("a node is not an object");
    SnapshotNode node;
    node.snapshot.range = {integer(n, "first"), integer(n, "last")};
    if (node.snapshot.range.first < 0 || node.snapshot.range.last < node.snapshot.range.first ||
        node.snapshot.range.last >= tree.frame_count)
      bad_tree(str_cat("node ", std::to_string(i), ": frames outside the motion"));
    const nlohmann::json& children = member(n, "children");
    if (!children.is_array() || (children.size() != 0 && children.size() != 2))
      bad_tree(str_cat("node ", std::to_string(i), ": 'children' is neither [] nor [left, right]"));
    if (children.size() == 2) {
      for (int c = 0; c < 2; ++c) {
        if (!children[static_cast<std::size_t>(c)].is_number_integer())
          bad_tree(str_cat("node ", std::to_string(i), ": a child is not a node index"));
        const int child = children[static_cast<std::size_t>(c)].get<int>();
        if (child < 0 || child >= i)
          bad_tree(str_cat("node ", std::to_string(i), ": a child is not an earlier node"));
        if (tree.nodes[static_cast<std::size_t>(child)].parent >= 0)
          bad_tree(str_cat("node ", std::to_string(i), ": a child has two parents"));
        node.children[static_cast<std::size_t>(c)] = child;
        tree.nodes[static_cast<std::size_t>(child)].parent = i;
      }
      const nlohmann::json& complexity = member(n, "complexity");
      node.complexity = number(complexity, "complexity");
    }
    node.aspect = number(member(n, "aspect"), "aspect");
    if (!(node.aspect > 0))
      bad_tree(str_cat("node ", std::to_string(i), ": the aspect is not positive"));
    const nlohmann::json& view = member(n, "view");
    if (!view.is_array() || view.size() != 3)
      bad_tree(str_cat("node ", std::to_string(i), ": 'view' is not [x, y, z]"));
    node.snapshot.view_direction = {number(view[0], "view"), number(view[1], "view"),
                                    number(view[2], "view")};
    const nlohmann::json& joints = member(n, "trajectory_joints");
    if (!joints.is_array() || joints.size() != 2 || !joints[0].is_string() ||
        !joints[1].is_string())
      bad_tree(str_cat("node ", std::to_string(i), ": 'trajectory_joints' is not two names"));
    for (int t = 0; t < 2; ++t) {
      const std::string name = joints[static_cast<std::size_t>(t)].get<std::string>();
      const auto [it, added] = joint_index.emplace(name, static_cast<int>(joint_names.size()));
      if (added) joint_names.push_back(name);
      node.snapshot.trajectory_joints[static_cast<std::size_t>(t)] = it->second;
    }
    const nlohmann::json& keys = member(n, "key_frames");
    if (!keys.is_array())
      bad_tree(str_cat("node ", std::to_string(i), ": 'key_frames' is not an array"));
    for (const nlohmann::json& key : keys) {
      if (!key.is_number_integer())
        bad_tree(str_cat("node ", std::to_string(i), ": a key frame is not a frame"));
      node.snapshot.key_frames.push_back(key.get<int>());
    }
    scene_json_of.push_back(&member(n, "scene"));
    tree.nodes.push_back(std::move(node));
  }
  // Every node but the root has a parent, and a parent's duration is its children's.
  for (int i = 0; i < count; ++i) {
    const SnapshotNode& node = tree.nodes[static_cast<std::size_t>(i)];
    if (i != tree.root && node.parent < 0)
      bad_tree(str_cat("node ", std::to_string(i), " has no parent"));
    if (!node.is_leaf()) {
      const FrameRange left = tree.nodes[static_cast<std::size_t>(node.children[0])].snapshot.range;
      const FrameRange right =
          tree.nodes[static_cast<std::size_t>(node.children[1])].snapshot.range;
      if (left.first != node.snapshot.range.first || right.last != node.snapshot.range.last ||
          left.last + 1 != right.first)
        bad_tree(str_cat("node ", std::to_string(i), ": its children do not tile its frames"));
    }
  }
  const FrameRange all = tree.nodes[static_cast<std::size_t>(tree.root)].snapshot.range;
  if (all.first != 0 || all.last != tree.frame_count - 1)
    bad_tree("the root does not cover every frame");
  if ((count + 1) / 2 * 2 - 1 != count) bad_tree("not a binary tree");
  for (int i = 0; i < tree.leaf_count(); ++i)
    if (!tree.nodes[static_cast<std::size_t>(i)].is_leaf()) bad_tree("leaves do not come first");
  tree.key_frame_pool.push_back(0);
  for (int i = 0; i < tree.leaf_count(); ++i)
    tree.key_frame_pool.push_back(tree.nodes[static_cast<std::size_t>(i)].snapshot.range.last);
  tree.key_frame_pool.erase(std::unique(tree.key_frame_pool.begin(), tree.key_frame_pool.end()),
                            tree.key_frame_pool.end());
  if (scenes) {
    out.scenes.reserve(scene_json_of.size());
    for (const nlohmann::json* scene : scene_json_of)
      out.scenes.push_back(node_scene(*scene, joint_names));
  }
  out.joint_names = std::move(joint_names);
  return out;
}

std::string build_tree_json(const std::string& path, const LoadOptions& options,
                            bool right_to_left) {
  const Poses poses = load_motion(path, options).poses;
  const BodyAnalysis body = analyze_body(poses);
  // On this thread alone: the catalog's pool is the parallelism.
  TreeOptions single;
  single.threads = 1;
  single.right_to_left = right_to_left;
  const SnapshotTree tree = build_snapshot_tree(poses, body, single);
  return snapshot_tree_json(tree, poses, make_tree_scenes(tree, poses, body.body));
}

CatalogMotion catalog_motion(CatalogEntry entry, const nlohmann::json& tree_json,
                             const PageGeometry& rows_geometry, const CatalogPageData& page_data) {
  // Without page data, only the plan's pictures are read.
  TreeWithScenes read = tree_from_json(tree_json, static_cast<bool>(page_data));
  CatalogMotion motion;
  motion.entry = std::move(entry);
  motion.frame_count = read.tree.frame_count;
  motion.frame_time = read.tree.frame_time;
  motion.plan = plan_pages(read.tree, rows_geometry, PlanRequest{.mode = PlanRequest::Mode::kFit});
  if (page_data) motion.page_data = page_data(read, motion.plan);
  for (const PageLayoutPage& page : motion.plan.pages)
    for (const RowLayout& row : page.rows)
      for (const PanelPlacement& panel : row.panels)
        motion.scenes.push_back(
            page_data
                ? std::move(read.scenes[static_cast<std::size_t>(panel.node)])
                : node_scene(
                      tree_json.at("nodes").at(static_cast<std::size_t>(panel.node)).at("scene"),
                      read.joint_names));
  return motion;
}

namespace {

// What a rows drawing and its plan depend on besides the tree: the look
// and every number of the rows' geometry, each as it is.
std::string rows_drawing_text(const PageGeometry& g, const std::string& look_digest) {
  std::string text = str_cat("look=", look_digest, ";geometry=");
  for (const double value :
       {g.width, g.height, g.margin_top, g.margin_right, g.margin_bottom, g.margin_left, g.gutter,
        g.row_gutter, g.panel_height, g.panel_height_max, g.caption_height, g.header_height,
        g.footer_height}) {
    char number[40];
    std::snprintf(number, sizeof number, "%.17g,", value);
    text += number;
  }
  return str_cat(text, std::to_string(g.rows_per_page), g.right_to_left ? ",rtl" : ",ltr");
}

using Json = nlohmann::json;

Json rect_json(const Rect& r) { return Json::array({r.x, r.y, r.w, r.h}); }

Rect rect_of(const Json& j) {
  return {j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>(),
          j.at(3).get<double>()};
}

// The subject of a drawing kept under `rows_key`: it names the entry, so
// that a foreign one is not taken.
std::string rows_subject(const std::string& rows_key) { return "dyncomic rows " + rows_key; }

// What the book needs of a motion besides its rows' drawing: its frames
// and plan, every number as it is (JSON's doubles read back exactly).
std::string rows_facts(const CatalogMotion& motion) {
  Json pages = Json::array();
  for (const PageLayoutPage& page : motion.plan.pages) {
    Json rows = Json::array();
    for (const RowLayout& row : page.rows) {
      Json panels = Json::array();
      for (const PanelPlacement& panel : row.panels)
        panels.push_back({panel.node, panel.number, panel.frames.first, panel.frames.last,
                          rect_json(panel.panel), rect_json(panel.caption), panel.natural_width});
      rows.push_back({row.y, row.height, row.width, std::move(panels)});
    }
    pages.push_back(std::move(rows));
  }
  return Json{{"frame_count", motion.frame_count},
              {"frame_time", motion.frame_time},
              {"mode", motion.plan.mode},
              {"row_cost", motion.plan.row_cost},
              {"pages", std::move(pages)}}
      .dump();
}

// The motion of a rows entry, or nullopt when its facts are not sound: a
// plan whose panels do not tile the motion's frames, a drawing that is not
// one of the rows' box.
std::optional<CatalogMotion> motion_of_rows(const CatalogEntry& entry, RowsCacheEntry cached,
                                            const CatalogBuildOptions& options,
                                            const std::string& rows_key) {
  CatalogMotion motion;
  try {
    const Json facts = Json::parse(cached.facts);
    motion.frame_count = facts.at("frame_count").get<int>();
    motion.frame_time = facts.at("frame_time").get<double>();
    motion.plan.geometry = options.rows_geometry;
    motion.plan.mode = facts.at("mode").get<std::string>();
    motion.plan.row_cost = facts.at("row_cost").get<double>();
    int next_frame = 0;
    for (const Json& page : facts.at("pages")) {
      PageLayoutPage& out_page = motion.plan.pages.emplace_back();
      for (const Json& row : page) {
        RowLayout& out_row = out_page.rows.emplace_back();
        out_row.y = row.at(0).get<double>();
        out_row.height = row.at(1).get<double>();
        out_row.width = row.at(2).get<double>();
        for (const Json& panel : row.at(3)) {
          PanelPlacement& p = out_row.panels.emplace_back();
          p.node = panel.at(0).get<int>();
          p.number = panel.at(1).get<int>();
          p.frames = {panel.at(2).get<int>(), panel.at(3).get<int>()};
          p.panel = rect_of(panel.at(4));
          p.caption = rect_of(panel.at(5));
          p.natural_width = panel.at(6).get<double>();
          if (p.node < 0 || p.frames.first != next_frame || p.frames.last < p.frames.first)
            return std::nullopt;
          next_frame = p.frames.last + 1;
        }
      }
    }
    if (motion.frame_count < 1 || next_frame != motion.frame_count || !(motion.frame_time > 0))
      return std::nullopt;
  } catch (const Json::exception&) {
    return std::nullopt;
  }
  const Rect box = rows_drawing_box(options.rows_geometry);
  if (!options.rows_drawing->check(cached.pdf, box, rows_subject(rows_key))) return std::nullopt;
  motion.entry = entry;
  motion.rows_pdf = std::move(cached.pdf);
  motion.from_cache = motion.rows_from_cache = true;
  return motion;
}

// Draws the motion's rows (freeing its pictures) and keeps them in the
// cache under `rows_key` (empty: no cache).
void draw_rows(CatalogMotion& motion, const CatalogBuildOptions& options,
               const std::string& rows_key) {
  std::vector<PanelContent> panels;
  std::size_t scene = 0;
  for (const PageLayoutPage& page : motion.plan.pages)
    for (const RowLayout& row : page.rows)
      for (const PanelPlacement& panel : row.panels)
        panels.push_back({panel.panel, std::move(motion.scenes[scene++]), std::nullopt});
  motion.scenes = {};
  // The subject names the entry (so that a foreign one is not taken); it is
  // not part of the book, whose bytes stay those of a run without the cache.
  motion.rows_pdf = options.rows_drawing->draw(panels, rows_drawing_box(options.rows_geometry),
                                               rows_key.empty() ? "" : rows_subject(rows_key));
  if (!rows_key.empty())
    write_rows_cache(*options.cache, rows_key, {rows_facts(motion), motion.rows_pdf});
}

// One motion, from the cache when it holds a sound entry, else built (and
// kept in the cache); its rows drawn when asked (and, when the cache holds
// them, taken from there without reading its tree).
CatalogMotion make_motion(const CatalogEntry& entry, const CatalogBuildOptions& options,
                          const std::string& look_digest) {
  // Rows that read right to left show their snapshots' travel so, as a
  // comic on such pages does.
  const bool right_to_left = options.rows_geometry.right_to_left;
  std::string rows_key;
  const auto finish = [&](CatalogMotion motion) {
    if (options.rows_drawing) draw_rows(motion, options, rows_key);
    return motion;
  };
  if (!options.cache) {
    return finish(catalog_motion(
        entry, nlohmann::json::parse(build_tree_json(entry.path, options.load, right_to_left)),
        options.rows_geometry, options.page_data));
  }
  std::string bytes;
  try {
    bytes = read_file_bytes(entry.path);
  } catch (const InputError&) {
    // The reader says why, in the words it would use without the cache.
    build_tree_json(entry.path, options.load, right_to_left);
    throw;
  }
  const std::string key = tree_cache_key(bytes, options.load, right_to_left);
  bytes = std::string();
  if (options.rows_drawing) {
    rows_key = rows_cache_key(key, rows_drawing_text(options.rows_geometry, look_digest));
    // Page data needs the whole tree: then the rows are drawn from it.
    if (!options.page_data) {
      if (std::optional<RowsCacheEntry> cached = read_rows_cache(*options.cache, rows_key))
        if (std::optional<CatalogMotion> motion =
                motion_of_rows(entry, std::move(*cached), options, rows_key))
          return std::move(*motion);
    }
  }
  if (std::optional<nlohmann::json> cached = read_tree_cache(*options.cache, key)) {
    std::optional<CatalogMotion> motion;
    try {
      motion = catalog_motion(entry, *cached, options.rows_geometry, options.page_data);
      motion->from_cache = true;
    } catch (const RequestError&) {
      // A foreign or damaged entry: rebuilt below, never trusted.
    }
    if (motion) return finish(std::move(*motion));
  }
  const std::string tree_json = build_tree_json(entry.path, options.load, right_to_left);
  write_tree_cache(*options.cache, key,
                   tree_cache_entry(key, fs::path(entry.path).filename().string(), tree_json));
  return finish(catalog_motion(entry, nlohmann::json::parse(tree_json), options.rows_geometry,
                               options.page_data));
}

}  // namespace

CatalogBuild build_catalog_motions(std::span<const CatalogEntry> entries,
                                   const CatalogBuildOptions& options,
                                   const std::function<void(const CatalogProgress&)>& progress) {
  // What an interrupted or killed run left half-written is swept first.
  if (options.cache) remove_stale_cache_temporaries(*options.cache);
  const std::string look_digest =
      options.rows_drawing ? content_digest(options.rows_drawing->look) : std::string();
  const int total = static_cast<int>(entries.size());
  std::vector<std::optional<CatalogMotion>> motions(entries.size());
  std::vector<std::optional<std::string>> failures(entries.size());
  std::mutex mutex;
  std::condition_variable changed;
  std::vector<int> finished;  // indices done since the last progress call
  std::exception_ptr unexpected;
  std::atomic<int> next{0};
  std::atomic<bool> stop{false};

  int active = 0;  // workers still running
  const auto work = [&] {
    for (;;) {
      const int i = stop.load() ? total : next.fetch_add(1);
      if (i >= total) break;
      const CatalogEntry& entry = entries[static_cast<std::size_t>(i)];
      std::optional<CatalogMotion> motion;
      std::optional<std::string> failure;
      try {
        motion = make_motion(entry, options, look_digest);
      } catch (const InputError& error) {
        failure = options.describe_input_error ? options.describe_input_error(error) : error.what();
      } catch (const RequestError& error) {
        failure = str_cat(entry.path, ": ", error.what());
      } catch (...) {
        const std::lock_guard lock(mutex);
        if (!unexpected) unexpected = std::current_exception();
        stop = true;
      }
      const std::lock_guard lock(mutex);
      if (failure && options.strict) stop = true;
      motions[static_cast<std::size_t>(i)] = std::move(motion);
      failures[static_cast<std::size_t>(i)] = std::move(failure);
      finished.push_back(i);
      changed.notify_one();
    }
    const std::lock_guard lock(mutex);
    --active;
    changed.notify_one();
  };

  const int threads = std::clamp(options.threads, 1, std::max(1, total));
  CatalogProgress state{0, total, 0, 0, ""};
  if (progress) progress(state);
  {
    std::vector<std::jthread> workers;
    std::unique_lock lock(mutex);
    active = threads;
    for (int t = 0; t < threads; ++t) workers.emplace_back(work);
    for (;;) {
      changed.wait(lock, [&] { return !finished.empty() || active == 0; });
      if (finished.empty()) break;
      std::vector<int> done;
      done.swap(finished);
      for (int i : done) {
        ++state.done;
        if (failures[static_cast<std::size_t>(i)]) ++state.failed;
        if (motions[static_cast<std::size_t>(i)] &&
            motions[static_cast<std::size_t>(i)]->from_cache)
          ++state.cached;
        state.current = entries[static_cast<std::size_t>(i)].path;
      }
      if (progress) {
        lock.unlock();
        progress(state);
        lock.lock();
      }
    }
  }
  if (unexpected) std::rethrow_exception(unexpected);
  CatalogBuild build;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    if (motions[i]) build.motions.push_back(std::move(*motions[i]));
    if (failures[i]) {
      build.failures.push_back({entries[i], *failures[i]});
      if (options.strict) break;
    }
  }
  return build;
}

}  // namespace dyncomic
