#include "dyncomic/tree/tree_json.h"

#include <algorithm>

#include <nlohmann/json.hpp>

#include "dyncomic/common/error.h"
#include "dyncomic/snapshot/scene_json.h"
#include "dyncomic/snapshot/snapshot_builder.h"

namespace dyncomic {

std::string display_joint_name(const Poses& poses, int joint) {
  const bool end_site =
      joint < static_cast<int>(poses.is_end_site.size()) && poses.is_end_site[joint] != 0;
  const int parent = poses.parents[joint];
  if (end_site && parent >= 0) return poses.joint_names[parent] + "/" + poses.joint_names[joint];
  return poses.joint_names[joint];
}

std::vector<std::string> display_joint_names(const Poses& poses) {
  std::vector<std::string> names;
  for (int j = 0; j < poses.joint_count(); ++j) names.push_back(display_joint_name(poses, j));
  return names;
}

std::vector<Scene2D> make_tree_scenes(const SnapshotTree& tree, const Poses& poses,
                                      const BodyModel& body) {
  std::vector<Scene2D> scenes;
  scenes.reserve(tree.nodes.size());
  for (const SnapshotNode& node : tree.nodes)
    scenes.push_back(make_scene(poses, body, node.snapshot));
  return scenes;
}

std::string snapshot_tree_json(const SnapshotTree& tree, const Poses& poses,
                               std::span<const Scene2D> scenes) {
  using Json = nlohmann::ordered_json;
  if (!scenes.empty() && scenes.size() != tree.nodes.size())
    throw RequestError("scenes", std::to_string(scenes.size()),
                       "one scene per node is needed, the tree has " +
                           std::to_string(tree.nodes.size()) + " nodes");
  const std::vector<std::string> names =
      scenes.empty() ? std::vector<std::string>{} : display_joint_names(poses);
  std::string out = "{\n";
  out += "  \"frame_count\": " + Json(tree.frame_count).dump() + ",\n";
  out += "  \"frame_time\": " + Json(tree.frame_time).dump() + ",\n";
  out += "  \"root\": " + Json(tree.root).dump() + ",\n";
  out += "  \"nodes\": [";
  for (std::size_t i = 0; i < tree.nodes.size(); ++i) {
    const SnapshotNode& node = tree.nodes[i];
    const Snapshot& s = node.snapshot;
    Json j;
    j["first"] = s.range.first;
    j["last"] = s.range.last;
    j["children"] = node.is_leaf() ? Json::array() : Json{node.children[0], node.children[1]};
    j["complexity"] = node.complexity ? Json(*node.complexity) : Json(nullptr);
    j["view"] = {s.view_direction.x(), s.view_direction.y(), s.view_direction.z()};
    j["trajectory_joints"] = {display_joint_name(poses, s.trajectory_joints[0]),
                              display_joint_name(poses, s.trajectory_joints[1])};
    j["key_frames"] = s.key_frames;
    j["aspect"] = node.aspect;
    if (!scenes.empty()) j["scene"] = scene_json(scenes[i], names);
    // Joint names are bytes from the file: invalid UTF-8 is written as U+FFFD.
    out += (i == 0 ? "\n    " : ",\n    ") +
           j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  }
  out += "\n  ]\n}\n";
  return out;
}

int tree_depth(const SnapshotTree& tree) {
  // Children precede parents, so one pass from the back gives every depth.
  std::vector<int> depth(tree.nodes.size(), 0);
  int deepest = 0;
  for (std::size_t i = tree.nodes.size(); i-- > 0;) {
    for (int child : tree.nodes[i].children) {
      if (child < 0) continue;
      depth[child] = depth[i] + 1;
      deepest = std::max(deepest, depth[child]);
    }
  }
  return deepest;
}

}  // namespace dyncomic
