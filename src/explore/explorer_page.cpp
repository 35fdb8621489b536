#include "dyncomic/explore/explorer_page.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include "dyncomic/compose/complexity_cuts.h"
#include "dyncomic/explore/page_assets.h"
#include "dyncomic/snapshot/scene_json.h"
#include "dyncomic/snapshot/snapshot_builder.h"

namespace dyncomic {
namespace {

using Json = nlohmann::ordered_json;

// A number rounded to `digits` decimals: projections to 1e-5 move no point
// by a hundredth of a picture unit.
double rounded(double value, int digits) {
  const double scale = std::pow(10.0, digits);
  return std::round(value * scale) / scale;
}

// The figure's drawn joints at every play_stride frame, for play: points
// (the joints the bones join, and each subject's head centre), the bones
// between them, and the positions, whole kSceneQuantum picture units of
// world space,
// packed (packed_ints) each against the same point's previous sample: small
// numbers, a tenth of a long motion's JSON numbers to read.
Json play_json(const Poses& poses, const BodyModel& body, int stride) {
  std::map<int, int> point_of_joint;
  Json bones = Json::array();
  const auto point = [&](int joint) {
    const auto [at, inserted] =
        point_of_joint.emplace(joint, static_cast<int>(point_of_joint.size()));
    return at->second;
  };
  for (const auto& [parent, child] : body.bones) {
    const int a = point(parent), b = point(child);
    bones.push_back(
        Json{a, b, side_number(body.joint_side[child]), std::max(0, body.joint_subject[child])});
  }
  std::vector<int> joints(point_of_joint.size());
  for (const auto& [joint, index] : point_of_joint) joints[index] = joint;
  std::vector<int> heads;  // per subject with a head: its subject
  for (int s = 0; s < body.subject_count; ++s)
    if (body.subjects[s].head >= 0) heads.push_back(s);
  const double unit = poses.body_height / kPictureUnitsPerBodyHeight;
  const double quantum = unit * kSceneQuantum;
  const std::size_t per_sample = joints.size() + heads.size();
  std::vector<long> values;
  values.reserve(per_sample * 3 * static_cast<std::size_t>(poses.frame_count / stride + 1));
  for (int f = 0; f < poses.frame_count; f += stride) {
    const auto add = [&](const Eigen::Vector3d& p) {
      for (int axis = 0; axis < 3; ++axis) values.push_back(std::lround(p[axis] / quantum));
    };
    for (const int joint : joints) add(poses.at(f, joint));
    for (const int s : heads) add(head_centre(poses, body, s, f));
  }
  return Json{{"stride", stride},
              {"points", static_cast<int>(per_sample)},
              {"joints", static_cast<int>(joints.size())},
              {"heads", heads},
              // In the scenes' units, as the figure is drawn in them.
              {"head_radius", rounded(body.head_radius / unit / kSceneQuantum, 1)},
              {"bones", bones},
              {"samples", (poses.frame_count + stride - 1) / stride},
              {"delta", packed_ints(values, static_cast<int>(per_sample * 3))}};
}

}  // namespace

int play_stride(double frame_time) {
  if (!(frame_time > 0) || !std::isfinite(frame_time)) return 1;
  return std::max(1, static_cast<int>(std::ceil(1.0 / (frame_time * kMaxPlayRate) - 1e-9)));
}

Json explorer_data(const SnapshotTree& tree, const Poses& poses, const BodyModel& body,
                   const ComicTemplate& look, const ExplorerRequest& request) {
  const double unit = poses.body_height / kPictureUnitsPerBodyHeight;
  std::vector<Scene2D> scenes;
  scenes.reserve(tree.nodes.size());
  for (const SnapshotNode& node : tree.nodes)
    scenes.push_back(make_scene(poses, body, node.snapshot));
  Json nodes = tree_nodes_json(tree, scenes);
  for (std::size_t i = 0; i < tree.nodes.size(); ++i) {
    const PictureProjection projection = picture_projection(poses, body, tree.nodes[i].snapshot);
    // The projection of world space in the scenes' units (play_json) to
    // the scene: kSceneQuantum picture units both.
    Json map = Json::array();
    for (int r = 0; r < 2; ++r)
      for (int c = 0; c < 3; ++c) map.push_back(rounded(projection.linear(r, c) * unit, 5));
    map.push_back(rounded(projection.offset.x() / kSceneQuantum, 2));
    map.push_back(rounded(projection.offset.y() / kSceneQuantum, 2));
    nodes[i]["m"] = std::move(map);
  }
  return Json{{"format", 2},
              {"title", request.title},
              {"motion", poses.source},
              {"print", request.print_command},
              {"output", request.output_name},
              {"frame_count", tree.frame_count},
              {"frame_time", tree.frame_time},
              {"root", tree.root},
              {"order", expansion_order(tree)},
              {"first_view", request.first_view.nodes},
              {"rows", row_rules_json()},
              {"look", look_json(look)},
              {"play", play_json(poses, body, play_stride(poses.frame_time))},
              {"nodes", std::move(nodes)}};
}

std::string explorer_html(const SnapshotTree& tree, const Poses& poses, const BodyModel& body,
                          const ComicTemplate& look, const ExplorerRequest& request) {
  const std::string data = embedded_json(explorer_data(tree, poses, body, look, request));
  const std::string title = html_escaped(request.title);
  const std::string script =
      std::string(page_draw_script()) + "\n" + std::string(explorer_page_script());
  const std::pair<std::string_view, std::string_view> texts[] = {{"@TITLE@", title},
                                                                 {"@STYLE@", explorer_page_style()},
                                                                 {"@SCRIPT@", script},
                                                                 {"@DATA@", data}};
  return filled_template(explorer_page_template(), texts);
}

}  // namespace dyncomic
