// The snapshot tree as JSON (the output of `dyncomic tree --json`).
#pragma once

#include <span>
#include <string>
#include <vector>

#include "dyncomic/motion/poses.h"
#include "dyncomic/snapshot/body_model.h"
#include "dyncomic/snapshot/scene2d.h"
#include "dyncomic/tree/snapshot_tree.h"

namespace dyncomic {

// The whole tree as one JSON object:
//   frame_count, frame_time (seconds), root (node index), nodes: an array in
//   SnapshotTree order (leaves in time order, then internal nodes in merge
//   order), each with
//     first, last        inclusive 0-based frames of its duration,
//     children           [] for a leaf, else [left, right] node indices,
//     complexity         Eq. 9's C of merging its children; null for a leaf,
//     view               unit view direction [x, y, z], y-up, towards the eye,
//     trajectory_joints  the two joint names (an end site as "Parent/End Site"),
//     key_frames         frame indices, ascending,
//     aspect             the picture's natural width / height,
//     scene              with `scenes` (one per node, make_tree_scenes): the
//                        node's picture (snapshot/scene_json.h,
//                        docs/scene-format.md).
// One node per line; numbers print the shortest text that reads back to the
// same double, so the same tree always gives the same bytes. `poses` gives
// the joint names.
std::string snapshot_tree_json(const SnapshotTree& tree, const Poses& poses,
                               std::span<const Scene2D> scenes = {});

// The picture of every node (make_scene), in node order. `body` is
// analyze_body(poses).body.
std::vector<Scene2D> make_tree_scenes(const SnapshotTree& tree, const Poses& poses,
                                      const BodyModel& body);

// Every joint's display_joint_name, in joint order.
std::vector<std::string> display_joint_names(const Poses& poses);

// A joint's name as the JSON shows it: end sites as "Parent/End Site".
std::string display_joint_name(const Poses& poses, int joint);

// Merges on the longest path from the root to a leaf (0 for a single leaf).
int tree_depth(const SnapshotTree& tree);

}  // namespace dyncomic
