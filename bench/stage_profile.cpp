// The whole path of `dyncomic comic MOTION -o OUT.pdf`, stage by stage, in
// CPU time (the machine is shared: CPU time is what one process costs,
// whatever else runs) and wall time, for the per-stage tables of
// bench/README.md.
//
// usage: stage_profile MOTION [--threads N] [--layout NAME] [--panels K]
//
// Reading is timed in its three parts (read_bvh_file, compute_world_positions,
// normalize_poses; other formats as one load_motion). The tree is built
// once on one thread (its total) and once on --threads N (default 0: one
// per core, wall time); its parts are then replayed, each on its own, on one
// thread: segmentation, the snapshots of the leaves and of the merged nodes
// (trajectory joints §4.1, key poses §4.2 and, the rest of make_snapshot, the
// view search §4.3 with its content; each with the node's aspect), and C_pose
// of every candidate merge the builder evaluated (the merges' order replayed
// on the list of live nodes). "merging, the rest" is the tree's total less
// those parts: the heap, the Eq. 9 terms besides C_pose, the entire view.
// Publishing: plan_pages (layout), make_comic_document (the pages' content)
// and render_document (drawing and PDF writing, which Cairo does as one).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <functional>
#include <string>
#include <sys/resource.h>
#include <vector>

#include "dyncomic/compose/page_planner.h"
#include "dyncomic/document/comic_pages.h"
#include "dyncomic/layout/resources.h"
#include "dyncomic/motion/bvh_reader.h"
#include "dyncomic/motion/forward_kinematics.h"
#include "dyncomic/motion/load.h"
#include "dyncomic/motion/normalize.h"
#include "dyncomic/render/document_renderer.h"
#include "dyncomic/snapshot/key_pose_selection.h"
#include "dyncomic/snapshot/segmentation.h"
#include "dyncomic/snapshot/snapshot_builder.h"
#include "dyncomic/snapshot/trajectory_selection.h"
#include "dyncomic/tree/combining_complexity.h"
#include "dyncomic/tree/tree_builder.h"

namespace dyncomic {
namespace {

double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}
double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}
double wall_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

struct Row {
  std::string name;
  double cpu = 0, wall = 0;
  int depth = 0;
};
std::vector<Row> rows;

// Times `work` and adds a row (depth 1: a part of the row above).
double timed(const std::string& name, const std::function<void()>& work, int depth = 0) {
  const double c = cpu_seconds(), w = wall_seconds();
  work();
  rows.push_back({name, cpu_seconds() - c, wall_seconds() - w, depth});
  return rows.back().cpu;
}

}  // namespace
}  // namespace dyncomic

int main(int argc, char** argv) {
  using namespace dyncomic;
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s MOTION [--threads N] [--layout NAME] [--panels K]\n", argv[0]);
    return 2;
  }
  const std::string path = argv[1];
  int threads = 0, panels = 0;
  std::string layout_name = "a4-storyboard";
  for (int i = 2; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--threads")
      threads = std::atoi(argv[i + 1]);
    else if (flag == "--layout")
      layout_name = argv[i + 1];
    else if (flag == "--panels")
      panels = std::atoi(argv[i + 1]);
    else
      return std::fprintf(stderr, "unknown flag %s\n", argv[i]), 2;
  }

  Poses poses;
  if (path.size() > 4 && path.substr(path.size() - 4) == ".bvh") {
    Motion motion;
    Poses file_space;
    timed("read (read_bvh_file: file, parse)", [&] { motion = read_bvh_file(path); });
    timed("forward kinematics", [&] { file_space = compute_world_positions(motion); });
    timed("normalise", [&] { poses = normalize_poses(std::move(file_space)); });
    timed("load_motion (the three above, as the command reads)",
          [&] { poses = load_motion(path).poses; });
  } else {
    timed("load_motion (read, FK, normalise)", [&] { poses = load_motion(path).poses; });
  }
  BodyAnalysis body;
  timed("body analysis (body model, pose clouds)", [&] { body = analyze_body(poses); });

  SnapshotTree tree;
  const double tree_cpu = timed("snapshot tree, 1 thread",
                                [&] { tree = build_snapshot_tree(poses, body, {.threads = 1}); });
  timed("snapshot tree, --threads " + std::to_string(threads) + " (wall is what counts)",
        [&] { build_snapshot_tree(poses, body, {.threads = threads}); });

  // The parts, replayed on one thread.
  double parts = 0;
  std::vector<FrameRange> leaves;
  parts += timed(
      "segmentation", [&] { leaves = segment_monotonic(poses, body.body); }, 1);
  SnapshotContext context(body, tree.key_frame_pool);
  parts += timed(
      "entire view (n*_entire)",
      [&] {
        const EntireView entire = find_entire_view(poses, context);
        context.entire_view = entire.direction;
        context.top_view_up = entire.top_view_up;
      },
      1);
  const int leaf_count = tree.leaf_count();
  for (const bool merged : {false, true}) {
    const int from = merged ? leaf_count : 0;
    const int to = merged ? static_cast<int>(tree.nodes.size()) : leaf_count;
    const std::string what = merged ? "merged nodes' snapshots" : "leaf snapshots";
    const double all = timed(
        what + " (with aspect)",
        [&] {
          for (int i = from; i < to; ++i) {
            const Snapshot s = make_snapshot(poses, tree.nodes[i].snapshot.range, context);
            scene_aspect(poses, body.body, s);
          }
        },
        1);
    parts += all;
    const double joints = timed(
        "  trajectory joints",
        [&] {
          for (int i = from; i < to; ++i)
            select_trajectory_joints(poses, body.body, tree.nodes[i].snapshot.range);
        },
        2);
    const double keys = timed(
        "  key poses",
        [&] {
          for (int i = from; i < to; ++i)
            select_key_frames(body.clouds, tree.nodes[i].snapshot.range, tree.key_frame_pool);
        },
        2);
    const double aspect = timed(
        "  aspect",
        [&] {
          for (int i = from; i < to; ++i) scene_aspect(poses, body.body, tree.nodes[i].snapshot);
        },
        2);
    rows.push_back({"  view search (the rest)", all - joints - keys - aspect, 0, 2});
  }
  // The candidates the builder evaluated: adjacent leaves, then at every
  // merge (in node order) the merged node with its two neighbours.
  std::vector<std::pair<int, int>> candidates;
  {
    std::vector<int> prev(tree.nodes.size(), -1), next(tree.nodes.size(), -1);
    for (int i = 0; i < leaf_count; ++i) {
      prev[i] = i - 1;
      next[i] = i + 1 < leaf_count ? i + 1 : -1;
      if (i + 1 < leaf_count) candidates.emplace_back(i, i + 1);
    }
    for (int m = leaf_count; m < static_cast<int>(tree.nodes.size()); ++m) {
      const auto [l, r] = tree.nodes[m].children;
      prev[m] = prev[l];
      next[m] = next[r];
      if (prev[m] >= 0) next[prev[m]] = m, candidates.emplace_back(prev[m], m);
      if (next[m] >= 0) prev[next[m]] = m, candidates.emplace_back(m, next[m]);
    }
  }
  parts += timed(
      "C_pose of " + std::to_string(candidates.size()) + " candidate merges",
      [&] {
        for (const auto& [a, b] : candidates)
          pose_complexity(body.clouds, tree.nodes[a].snapshot.range, tree.nodes[b].snapshot.range);
      },
      1);
  rows.push_back({"merging, the rest", tree_cpu - parts, 0, 1});

  // Two threads, by CPU accounting: the builder's parallel steps replayed on
  // one thread, each task timed on its own, then scheduled as WorkerPool
  // schedules them (in index order, each to the first free thread): every
  // leaf's snapshot; the C_pose halves of adjacent leaves; then, merge by
  // merge, the merged node's snapshot and the four halves of its two new
  // candidates, which must all end before the next merge. What is left of
  // the 1-thread CPU time (segmentation, the entire view, the heap) is serial.
  {
    std::vector<double> durations;
    auto makespan = [&](int workers) {
      std::vector<double> free_at(static_cast<std::size_t>(workers), 0.0);
      for (const double d : durations) *std::min_element(free_at.begin(), free_at.end()) += d;
      return *std::max_element(free_at.begin(), free_at.end());
    };
    auto task = [&](const std::function<void()>& work) {
      const double c = thread_cpu_seconds();
      work();
      durations.push_back(thread_cpu_seconds() - c);
    };
    double parallel_cpu = 0, two_threads = 0;
    auto step = [&] {
      for (const double d : durations) parallel_cpu += d;
      two_threads += makespan(2);
      durations.clear();
    };
    auto snapshot_task = [&](int i) {
      task([&] {
        const Snapshot s = make_snapshot(poses, tree.nodes[i].snapshot.range, context);
        scene_aspect(poses, body.body, s);
      });
    };
    auto halves_task = [&](int a, int b) {
      const FrameRange ra = tree.nodes[a].snapshot.range, rb = tree.nodes[b].snapshot.range;
      task([&] { directed_pose_complexity(body.clouds, ra, rb); });
      task([&] { directed_pose_complexity(body.clouds, rb, ra); });
    };
    for (int i = 0; i < leaf_count; ++i) snapshot_task(i);
    step();
    for (int i = 0; i + 1 < leaf_count; ++i) halves_task(i, i + 1);
    step();
    std::vector<int> prev(tree.nodes.size(), -1), next(tree.nodes.size(), -1);
    for (int i = 0; i < leaf_count; ++i) {
      prev[i] = i - 1;
      next[i] = i + 1 < leaf_count ? i + 1 : -1;
    }
    for (int m = leaf_count; m < static_cast<int>(tree.nodes.size()); ++m) {
      const auto [l, r] = tree.nodes[m].children;
      prev[m] = prev[l];
      next[m] = next[r];
      if (prev[m] >= 0) next[prev[m]] = m;
      if (next[m] >= 0) prev[next[m]] = m;
      snapshot_task(m);
      if (prev[m] >= 0) halves_task(prev[m], m);
      if (next[m] >= 0) halves_task(m, next[m]);
      step();
    }
    const double serial = tree_cpu - parallel_cpu;
    std::printf(
        "tree on 2 threads by CPU accounting: parallel steps %.3f s CPU in %.3f s on 2 "
        "threads, serial %.3f s: %.3f s, %.2fx less than 1 thread; %.0f%% of the tree's "
        "wall on 2 threads is serial\n",
        parallel_cpu, two_threads, serial, serial + two_threads, tree_cpu / (serial + two_threads),
        100 * serial / (serial + two_threads));
  }

  const DataDirs dirs{DYNCOMIC_SOURCE_DIR};
  const Layout layout = load_layout(layout_name, dirs);
  const ComicTemplate look = load_template("classic", dirs);
  PlanRequest request;
  if (panels > 0) request = {.mode = PlanRequest::Mode::kPanels, .panels = panels};
  PageLayout plan;
  timed("layout (plan_pages)", [&] { plan = plan_pages(tree, layout.geometry, request); });
  ComicDocument document;
  const ComicSection section{&poses, &body.body, &tree, &plan, ""};
  timed("pages' content (make_comic_document)",
        [&] { document = make_comic_document(std::span(&section, 1), layout, ""); });
  std::string pdf;
  timed("drawing and PDF writing (render_document)",
        [&] { pdf = render_document(document, look, RenderOptions{}); });

  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  int panel_total = 0;
  for (const PageLayoutPage& page : plan.pages)
    for (const RowLayout& row : page.rows) panel_total += static_cast<int>(row.panels.size());
  std::printf("%s: %d frames, %d leaves; %s: %zu pages, %d panels, %.1f MB of PDF\n", path.c_str(),
              poses.frame_count, leaf_count, layout_name.c_str(), plan.pages.size(), panel_total,
              static_cast<double>(pdf.size()) / 1e6);
  std::printf("%-62s %9s %9s\n", "stage", "CPU s", "wall s");
  for (const Row& row : rows) {
    if (row.wall > 0)
      std::printf("%*s%-*s %9.3f %9.3f\n", 2 * row.depth, "", 62 - 2 * row.depth, row.name.c_str(),
                  row.cpu, row.wall);
    else
      std::printf("%*s%-*s %9.3f %9s\n", 2 * row.depth, "", 62 - 2 * row.depth, row.name.c_str(),
                  row.cpu, "");
  }
  std::printf("peak memory of this program: %ld MB\n", usage.ru_maxrss / 1024);
  return 0;
}
