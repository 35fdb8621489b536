// `dyncomic tree`: build the snapshot tree of a motion (§5), print a summary,
// optionally write the whole tree as JSON.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <numbers>
#include <sstream>
#include <string>

#include "dyncomic/catalog/tree_cache.h"
#include "dyncomic/cli/commands.h"
#include "dyncomic/cli/motion_input.h"
#include "dyncomic/cli/number_text.h"
#include "dyncomic/cli/output.h"
#include "dyncomic/document/captions.h"
#include "dyncomic/tree/tree_builder.h"
#include "dyncomic/tree/tree_json.h"

namespace dyncomic::cli {
namespace {

struct TreeOptions {
  MotionInput input;
  std::string json;     // --json FILE; "-" for standard output; "" for none
  bool scenes = false;  // --scenes: every node's picture in the JSON
  std::string cache;    // --cache DIR: keep the tree in the catalog's tree cache
};

std::string summary(const SnapshotTree& tree, const Poses& poses, double seconds) {
  std::ostringstream out;
  const double rate = poses.frame_time > 0 ? 1.0 / poses.frame_time : 0.0;
  out << poses.source << ": " << poses.frame_count << " frames at " << number_text("%.4g", rate)
      << " fps (" << number_text("%.2f", poses.duration()) << " s)\n";
  out << "snapshot tree: " << tree.leaf_count()
      << (tree.leaf_count() == 1 ? " leaf, " : " leaves, ") << tree.nodes.size()
      << (tree.nodes.size() == 1 ? " node" : " nodes") << ", depth " << tree_depth(tree) << "\n";
  double low = 0, high = 0;
  bool any = false;
  for (const SnapshotNode& node : tree.nodes) {
    if (!node.complexity) continue;
    low = any ? std::min(low, *node.complexity) : *node.complexity;
    high = any ? std::max(high, *node.complexity) : *node.complexity;
    any = true;
  }
  if (any)
    out << "combining complexity of the merges: " << number_text("%.4f", low) << " to "
        << number_text("%.4f", high) << "\n";
  else
    out << "combining complexity of the merges: none (a single leaf)\n";
  const Snapshot& root = tree.nodes[tree.root].snapshot;
  const double elevation =
      std::asin(std::clamp(root.view_direction.y(), -1.0, 1.0)) * 180.0 / std::numbers::pi;
  out << "root: view (" << number_text("%.3f", root.view_direction.x()) << ", "
      << number_text("%.3f", root.view_direction.y()) << ", "
      << number_text("%.3f", root.view_direction.z()) << "), elevation "
      << number_text("%.0f", elevation) << " deg; trajectories "
      << display_joint_name(poses, root.trajectory_joints[0]) << " and "
      << display_joint_name(poses, root.trajectory_joints[1]) << "; " << root.key_frames.size()
      << " key pose" << (root.key_frames.size() == 1 ? "" : "s") << "\n";
  out << "built in " << number_text("%.2f", seconds) << " s\n";
  return out.str();
}

}  // namespace

void add_tree_command(CLI::App& app) {
  auto options = std::make_shared<TreeOptions>();
  auto* command = app.add_subcommand(
      "tree", "Build the snapshot tree of a motion and print a summary (or write it as JSON)");
  command->description(
      "Builds the snapshot tree of Choi et al. 2013 (§5): the motion is cut into monotonic\n"
      "segments (the leaves, §5.1), each drawn as a snapshot (§4: two trajectories, key poses\n"
      "from the pool of segment ends, an optimised orthographic view); then the adjacent pair\n"
      "of least combining complexity (Eq. 9: view change, pose difference, merged duration)\n"
      "is merged, again and again, until one root covers every frame.\n"
      "\n"
      "Prints the number of leaves and nodes, the depth, the range of combining complexities\n"
      "and the time taken. With --json, writes the whole tree: frame_count, frame_time, root\n"
      "(a node index) and nodes, each with first and last (inclusive 0-based frames),\n"
      "children ([] or [left, right]), complexity (null for leaves), view (unit vector towards\n"
      "the eye, y-up), trajectory_joints (two joint names; end sites as 'Parent/End Site'),\n"
      "key_frames and aspect (picture width / height); with --scenes also each node's scene:\n"
      "the picture itself in picture units (docs/scene-format.md). The same input always gives\n"
      "the same JSON, byte for byte.");
  add_motion_input(*command, options->input);
  add_jobs_option(*command, options->input.jobs);
  command
      ->add_option("--json", options->json,
                   "Write the tree as JSON to FILE ('-' for standard output; the summary then "
                   "goes to standard error)")
      ->type_name("FILE");
  command
      ->add_flag("--scenes", options->scenes,
                 "With --json: add each node's picture (key poses, trajectories, floor; picture "
                 "units, docs/scene-format.md)")
      ->needs("--json");
  command
      ->add_option("--cache", options->cache,
                   "Keep the tree (with its scenes) in the tree cache DIR that `dyncomic catalog "
                   "--cache DIR` reads; a file already there is not built again")
      ->type_name("DIR");
  command->callback([options] {
    const std::string inputs[] = {options->input.path};
    check_output_path("--json", options->json, inputs);
    std::string key;
    if (!options->cache.empty()) {
      if (options->input.path == "-")
        throw UsageError("--cache: a motion from standard input has no file to key it by");
      key = tree_cache_key(read_file_bytes(options->input.path), load_options(options->input));
      if (options->json.empty() && read_tree_cache(options->cache, key)) {
        std::cout << options->input.path << ": already in the cache ("
                  << tree_cache_path(options->cache, key).string() << ")\n";
        return;
      }
    }
    const auto start = std::chrono::steady_clock::now();
    const Poses poses = load_poses(options->input);
    const BodyAnalysis body = analyze_body(poses);
    const SnapshotTree tree = build_snapshot_tree(poses, body, {.threads = options->input.jobs});
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const bool with_scenes = options->scenes || !options->cache.empty();
    const std::vector<Scene2D> scenes =
        with_scenes ? make_tree_scenes(tree, poses, body.body) : std::vector<Scene2D>{};
    if (!options->cache.empty()) {
      remove_stale_cache_temporaries(options->cache);
      const std::string json = snapshot_tree_json(tree, poses, scenes);
      if (!write_tree_cache(options->cache, key,
                            tree_cache_entry(key, motion_file_name(poses), json)))
        throw InputError({options->cache, 0, 0}, "cannot write the tree cache folder");
    }
    if (!options->json.empty()) {
      const std::vector<Scene2D> shown = options->scenes ? scenes : std::vector<Scene2D>{};
      write_output(options->json, snapshot_tree_json(tree, poses, shown));
    }
    (options->json == "-" ? std::cerr : std::cout) << summary(tree, poses, seconds);
  });
}

}  // namespace dyncomic::cli
