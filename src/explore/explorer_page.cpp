#include "dyncomic/explore/explorer_page.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <map>
#include <utility>

#include "dyncomic/compose/complexity_cuts.h"
#include "dyncomic/compose/panel_width.h"
#include "dyncomic/compose/row_wrapping.h"
#include "dyncomic/explore/page_assets.h"
#include "dyncomic/snapshot/scene_json.h"
#include "dyncomic/snapshot/snapshot_builder.h"

namespace dyncomic {
namespace {

using Json = nlohmann::ordered_json;

// The panel height the page draws at, in points of the template (1 pt is
// 4/3 CSS px): a storyboard's 40 mm panel, so the template's line widths
// look on screen as they do on paper.
constexpr double kScreenPanelHeight = 40 * 72 / 25.4;
// Between panels of a row and between rows, points: a storyboard's gutter.
constexpr double kScreenGutter = 6;

// A number rounded to `digits` decimals: the page needs no more (views and
// projections to 1e-5 move no point by a hundredth of a picture unit).
double rounded(double value, int digits) {
  const double scale = std::pow(10.0, digits);
  return std::round(value * scale) / scale;
}

Json color_json(const Color& c) {
  const auto byte = [](double v) {
    return static_cast<int>(std::lround(std::clamp(v, 0.0, 1.0) * 255));
  };
  return Json{byte(c.r), byte(c.g), byte(c.b), rounded(c.a, 3)};
}

// A scene as the page draws it (docs/explorer.md): the scene JSON of
// docs/scene-format.md flattened into arrays of whole numbers.
Json compact_scene(const Scene2D& scene, const Snapshot& snapshot) {
  Json subjects = Json::array();
  for (const Scene2D::Subject& subject : scene.subjects) {
    Json poses = Json::array();
    for (const Scene2D::KeyPose& pose : subject.key_poses) {
      Json bones = Json::array();
      for (const Scene2D::Bone& bone : pose.bones) {
        for (const double v : {bone.from.x(), bone.from.y(), bone.to.x(), bone.to.y()})
          bones.push_back(static_cast<long>(v));
        bones.push_back(side_number(bone.side));
      }
      Json head = nullptr;
      if (pose.head) {
        head = Json::array();
        for (const double v : {pose.head->centre.x(), pose.head->centre.y(), pose.head->radius,
                               pose.head->nose.x(), pose.head->nose.y()})
          head.push_back(static_cast<long>(v));
      }
      poses.push_back(Json{{"f", pose.frame}, {"g", pose.ghost}, {"b", bones}, {"h", head}});
    }
    Json trajectories = Json::array();
    for (const Scene2D::Trajectory& trajectory : subject.trajectories) {
      Json points = Json::array();
      for (const Eigen::Vector2d& p : trajectory.points) {
        points.push_back(static_cast<long>(p.x()));
        points.push_back(static_cast<long>(p.y()));
      }
      // Which of the snapshot's two trajectories: the template's colour.
      const int which = trajectory.joint == snapshot.trajectory_joints[0] ? 0 : 1;
      trajectories.push_back(Json{{"k", which}, {"a", trajectory.arrow}, {"p", points}});
    }
    subjects.push_back(Json{{"k", poses}, {"t", trajectories}});
  }
  return Json{{"w", static_cast<long>(scene.size.x())},
              {"h", static_cast<long>(scene.size.y())},
              {"floor", scene.floor_y ? Json(static_cast<long>(*scene.floor_y)) : Json(nullptr)},
              {"s", subjects}};
}

Json look_json(const ComicTemplate& look) {
  Json subjects = Json::array();
  const int looks = 1 + static_cast<int>(look.subjects.size());
  for (int s = 0; s < looks; ++s) {
    const FigureColors c = figure_colors(look, s);
    subjects.push_back(Json{color_json(c.centre), color_json(c.left), color_json(c.right)});
  }
  Json trajectories = Json::array();
  for (const TrajectoryStyle& t : look.trajectories)
    trajectories.push_back(
        Json{{"color", color_json(t.color)}, {"width", t.width}, {"dash", t.dash}});
  return Json{{"name", look.name},
              {"page", color_json(look.page_color)},
              {"fill", color_json(look.panel.fill)},
              {"frame", look.panel.frame == FrameStyle::kNone ? 0 : look.panel.frame_width},
              {"frame_color", color_json(look.panel.frame_color)},
              {"corner", look.panel.frame == FrameStyle::kRounded ? look.panel.corner_radius : 0},
              {"padding", look.panel.padding},
              {"limb", look.figure.width},
              {"head_scale", look.figure.head_scale},
              {"ghost_lightest", look.figure.ghost_lightest},
              {"halo", look.figure.halo},
              {"subjects", subjects},
              {"trajectories", trajectories},
              {"cue", look.cue == DirectionCue::kNone ? 0 : look.cue_size},
              {"ground", look.ground.style == GroundStyle::kNone ? 0 : look.ground.width},
              {"ground_color", color_json(look.ground.color)},
              {"axis", color_json(look.timebar.axis)},
              {"link", color_json(look.timebar.link)},
              {"text", color_json(look.caption_font.color)}};
}

// `value` zigzag-coded (0, −1, 1, −2, … as 0, 1, 2, 3, …) in little-endian
// base-128 digits, the high bit set on all but the last: the differences of
// play_json are mostly below 64, one byte each.
void append_varint(std::string& out, long value) {
  unsigned long zigzag = value < 0 ? ((static_cast<unsigned long>(-(value + 1))) << 1) | 1u
                                   : static_cast<unsigned long>(value) << 1;
  while (zigzag >= 0x80) {
    out += static_cast<char>((zigzag & 0x7F) | 0x80);
    zigzag >>= 7;
  }
  out += static_cast<char>(zigzag);
}

// RFC 4648 base64, with padding: what the page's atob reads.
std::string base64(std::string_view bytes) {
  static constexpr char kDigits[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const auto byte = [&](std::size_t k) {
      return k < bytes.size() ? static_cast<unsigned>(static_cast<unsigned char>(bytes[k])) : 0u;
    };
    const unsigned triple = byte(i) << 16 | byte(i + 1) << 8 | byte(i + 2);
    out += kDigits[triple >> 18 & 63];
    out += kDigits[triple >> 12 & 63];
    out += i + 1 < bytes.size() ? kDigits[triple >> 6 & 63] : '=';
    out += i + 2 < bytes.size() ? kDigits[triple & 63] : '=';
  }
  return out;
}

// The figure's drawn joints at every play_stride frame, for play: points
// (the joints the bones join, and each subject's head centre), the bones
// between them, and the positions, whole picture units of world space,
// each a difference from the same point's previous sample (small numbers),
// as varints in base64: a tenth of a long motion's JSON numbers to read.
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
  const std::size_t per_sample = joints.size() + heads.size();
  std::vector<long> previous(per_sample * 3, 0);
  std::string samples;
  for (int f = 0; f < poses.frame_count; f += stride) {
    std::size_t k = 0;
    const auto add = [&](const Eigen::Vector3d& p) {
      for (int axis = 0; axis < 3; ++axis, ++k) {
        const long q = std::lround(p[axis] / unit);
        append_varint(samples, q - previous[k]);
        previous[k] = q;
      }
    };
    for (const int joint : joints) add(poses.at(f, joint));
    for (const int s : heads) add(head_centre(poses, body, s, f));
  }
  return Json{{"stride", stride},
              {"points", static_cast<int>(per_sample)},
              {"joints", static_cast<int>(joints.size())},
              {"heads", heads},
              {"head_radius", std::lround(body.head_radius / unit)},
              {"bones", bones},
              {"samples", (poses.frame_count + stride - 1) / stride},
              {"delta", base64(samples)}};
}

}  // namespace

int play_stride(double frame_time) {
  if (!(frame_time > 0) || !std::isfinite(frame_time)) return 1;
  return std::max(1, static_cast<int>(std::ceil(1.0 / (frame_time * kMaxPlayRate) - 1e-9)));
}

Json explorer_data(const SnapshotTree& tree, const Poses& poses, const BodyModel& body,
                   const ComicTemplate& look, const ExplorerRequest& request) {
  const double unit = poses.body_height / kPictureUnitsPerBodyHeight;
  Json nodes = Json::array();
  for (const SnapshotNode& node : tree.nodes) {
    const Snapshot& s = node.snapshot;
    const Scene2D scene = make_scene(poses, body, s);
    const PictureProjection projection = picture_projection(poses, body, s);
    // The projection of whole picture units of world space (play_json).
    Json map = Json::array();
    for (int r = 0; r < 2; ++r)
      for (int c = 0; c < 3; ++c) map.push_back(rounded(projection.linear(r, c) * unit, 5));
    map.push_back(rounded(projection.offset.x(), 1));
    map.push_back(rounded(projection.offset.y(), 1));
    nodes.push_back(
        Json{{"f", s.range.first},
             {"l", s.range.last},
             {"c", node.is_leaf() ? Json(nullptr) : Json{node.children[0], node.children[1]}},
             {"p", node.parent},
             {"x", node.complexity ? Json(rounded(*node.complexity, 4)) : Json(nullptr)},
             {"v", Json{rounded(s.view_direction.x(), 3), rounded(s.view_direction.y(), 3),
                        rounded(s.view_direction.z(), 3)}},
             {"a", rounded(node.aspect, 4)},
             {"m", map},
             {"s", compact_scene(scene, s)}});
  }
  return Json{{"format", 1},
              {"title", request.title},
              {"motion", poses.source},
              {"print", request.print_command},
              {"output", request.output_name},
              {"frame_count", tree.frame_count},
              {"frame_time", tree.frame_time},
              {"root", tree.root},
              {"order", expansion_order(tree)},
              {"first_view", request.first_view.nodes},
              // The rules of compose/ that the page repeats (compose/panel_width.h,
              // compose/row_wrapping.h), so its rows are the planner's.
              {"rows", Json{{"panel_height", kScreenPanelHeight},
                            {"gutter", kScreenGutter},
                            {"min_aspect", kMinPanelAspect},
                            {"max_aspect", kMaxPanelAspect},
                            {"min_row_scale", kMinRowScale},
                            {"max_row_stretch", kMaxRowStretch}}},
              {"look", look_json(look)},
              {"play", play_json(poses, body, play_stride(poses.frame_time))},
              {"nodes", nodes}};
}

std::string script_safe_json(std::string_view json) {
  std::string out;
  out.reserve(json.size() + json.size() / 64);
  for (std::size_t i = 0; i < json.size(); ++i) {
    const char c = json[i];
    if (c == '<') {
      out += "\\u003c";
    } else if (c == '>') {
      out += "\\u003e";
    } else if (c == '&') {
      out += "\\u0026";
    } else if (c == '\xE2' && i + 2 < json.size() && json[i + 1] == '\x80' &&
               (json[i + 2] == '\xA8' || json[i + 2] == '\xA9')) {
      out += json[i + 2] == '\xA8' ? "\\u2028" : "\\u2029";
      i += 2;
    } else {
      out += c;
    }
  }
  return out;
}

std::string html_escaped(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string explorer_html(const SnapshotTree& tree, const Poses& poses, const BodyModel& body,
                          const ComicTemplate& look, const ExplorerRequest& request) {
  // The JSON outside strings is ASCII; inside them, invalid UTF-8 is replaced
  // rather than refused (a title is any text).
  const std::string data =
      explorer_data(tree, poses, body, look, request)
          .dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
  const std::string title = html_escaped(request.title);
  const std::pair<std::string_view, std::string_view> texts[] = {
      {"@TITLE@", title},
      {"@STYLE@", explorer_page_style()},
      {"@SCRIPT@", explorer_page_script()},
      {"@DATA@", ""}};
  const std::string safe_data = script_safe_json(data);
  // One pass over the template: what is put in is never searched for markers.
  const std::string_view page_template = explorer_page_template();
  std::string page;
  page.reserve(page_template.size() + safe_data.size() + explorer_page_script().size());
  std::size_t at = 0;
  while (at < page_template.size()) {
    std::size_t next = std::string_view::npos;
    std::size_t which = 0;
    for (std::size_t i = 0; i < std::size(texts); ++i) {
      const std::size_t found = page_template.find(texts[i].first, at);
      if (found < next) {
        next = found;
        which = i;
      }
    }
    if (next == std::string_view::npos) {
      page += page_template.substr(at);
      break;
    }
    page += page_template.substr(at, next - at);
    page += texts[which].first == "@DATA@" ? std::string_view(safe_data) : texts[which].second;
    at = next + texts[which].first.size();
  }
  return page;
}

}  // namespace dyncomic
