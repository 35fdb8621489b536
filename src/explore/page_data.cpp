#include "dyncomic/explore/page_data.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "dyncomic/compose/panel_width.h"
#include "dyncomic/compose/row_wrapping.h"
#include "dyncomic/snapshot/scene_json.h"

namespace dyncomic {
namespace {

using Json = nlohmann::ordered_json;

// The panel height the pages draw at, in points of the template (1 pt is
// 4/3 CSS px): a storyboard's 40 mm panel, so the template's line widths
// look on screen as they do on paper.
constexpr double kScreenPanelHeight = 40 * 72 / 25.4;
// Between panels of a row and between rows, points: a storyboard's gutter.
constexpr double kScreenGutter = 6;
// A scene's coordinates are whole numbers of this many picture units
// (kPictureUnitsPerBodyHeight a body's height): a node's picture is some
// 1,300 of them high, drawn in a panel of 100 to 140 CSS px, so 4 are under
// half a pixel, and the numbers a quarter as large pack in fewer bytes.
constexpr double kQuantum = kSceneQuantum;
// A key pose's bones are packed five numbers at a time (x1, y1, x2, y2,
// side), each against the same number of the bone before; a trajectory's
// points two at a time (x, y).
constexpr int kBoneLag = 5;
constexpr int kPointLag = 2;

// A number rounded to `digits` decimals: the pages need no more (views to
// 1e-3, aspects to 1e-4 change no panel by a pixel).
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

// A scene coordinate in whole quanta.
long quantised(double v) { return std::lround(v / kQuantum); }

// A trajectory's points (one a frame) are thinned to those that keep the
// line within this many quanta of every point (Ramer–Douglas–Peucker): a
// quantum is under half a pixel, and a slow stretch of a long node's line
// holds many points on one straight run.
constexpr double kTrajectoryTolerance = 1;

// `xy` (x, y, x, y, ...) without the points the line through the others
// passes within kTrajectoryTolerance of; the first and last kept.
std::vector<long> thinned(const std::vector<long>& xy) {
  const std::size_t n = xy.size() / 2;
  if (n <= 2) return xy;
  std::vector<bool> keep(n, false);
  keep[0] = keep[n - 1] = true;
  std::vector<std::pair<std::size_t, std::size_t>> spans = {{0, n - 1}};
  while (!spans.empty()) {
    const auto [a, b] = spans.back();
    spans.pop_back();
    const double ax = static_cast<double>(xy[2 * a]), ay = static_cast<double>(xy[2 * a + 1]);
    const double dx = static_cast<double>(xy[2 * b]) - ax,
                 dy = static_cast<double>(xy[2 * b + 1]) - ay;
    const double length = std::hypot(dx, dy);
    double farthest = 0;
    std::size_t at = a;
    for (std::size_t i = a + 1; i < b; ++i) {
      const double px = static_cast<double>(xy[2 * i]) - ax,
                   py = static_cast<double>(xy[2 * i + 1]) - ay;
      // The distance to the chord, or to its start where it is a point.
      const double d = length > 0 ? std::abs(px * dy - py * dx) / length : std::hypot(px, py);
      if (d > farthest) {
        farthest = d;
        at = i;
      }
    }
    if (farthest > kTrajectoryTolerance) {
      keep[at] = true;
      spans.push_back({a, at});
      spans.push_back({at, b});
    }
  }
  std::vector<long> out;
  for (std::size_t i = 0; i < n; ++i) {
    if (!keep[i]) continue;
    out.push_back(xy[2 * i]);
    out.push_back(xy[2 * i + 1]);
  }
  return out;
}

// The digits of packed_ints: RFC 4648's base64 alphabet, each digit six
// bits, five of the value and the sixth (0x20) set on all but its last.
constexpr char kDigits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

// `value` zigzag-coded (0, −1, 1, −2, … as 0, 1, 2, 3, …) in base64 digits
// of five bits, the lowest first (a source map's "base64 VLQ").
void append_digits(std::string& out, long value) {
  unsigned long zigzag = value < 0 ? ((static_cast<unsigned long>(-(value + 1))) << 1) | 1u
                                   : static_cast<unsigned long>(value) << 1;
  while (zigzag >= 0x20) {
    out += kDigits[(zigzag & 0x1F) | 0x20];
    zigzag >>= 5;
  }
  out += kDigits[zigzag];
}

// A scene as the pages draw it (docs/explorer.md): the scene JSON of
// docs/scene-format.md flattened into whole numbers, bones and trajectory
// points packed.
Json compact_scene(const Scene2D& scene, const Snapshot& snapshot) {
  Json subjects = Json::array();
  std::vector<long> values;
  for (const Scene2D::Subject& subject : scene.subjects) {
    Json poses = Json::array();
    for (const Scene2D::KeyPose& pose : subject.key_poses) {
      values.clear();
      for (const Scene2D::Bone& bone : pose.bones) {
        for (const double v : {bone.from.x(), bone.from.y(), bone.to.x(), bone.to.y()})
          values.push_back(quantised(v));
        values.push_back(side_number(bone.side));
      }
      Json head = nullptr;
      if (pose.head) {
        head = Json::array();
        for (const double v : {pose.head->centre.x(), pose.head->centre.y(), pose.head->radius,
                               pose.head->nose.x(), pose.head->nose.y()})
          head.push_back(quantised(v));
      }
      poses.push_back(Json{
          {"f", pose.frame}, {"g", pose.ghost}, {"b", packed_ints(values, kBoneLag)}, {"h", head}});
    }
    Json trajectories = Json::array();
    for (const Scene2D::Trajectory& trajectory : subject.trajectories) {
      values.clear();
      for (const Eigen::Vector2d& p : trajectory.points) {
        values.push_back(quantised(p.x()));
        values.push_back(quantised(p.y()));
      }
      // Which of the snapshot's two trajectories: the template's colour.
      const int which = trajectory.joint == snapshot.trajectory_joints[0] ? 0 : 1;
      trajectories.push_back(Json{
          {"k", which}, {"a", trajectory.arrow}, {"p", packed_ints(thinned(values), kPointLag)}});
    }
    subjects.push_back(Json{{"k", poses}, {"t", trajectories}});
  }
  return Json{{"w", std::max(1L, quantised(scene.size.x()))},
              {"h", std::max(1L, quantised(scene.size.y()))},
              {"floor", scene.floor_y ? Json(quantised(*scene.floor_y)) : Json(nullptr)},
              {"s", subjects}};
}

}  // namespace

std::string packed_ints(std::span<const long> values, int lag) {
  std::string text;
  text.reserve(values.size() + values.size() / 4);
  const std::size_t back = static_cast<std::size_t>(std::max(1, lag));
  for (std::size_t i = 0; i < values.size(); ++i)
    append_digits(text, values[i] - (i >= back ? values[i - back] : 0));
  return text;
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

Json row_rules_json() {
  // The rules of compose/ that the pages repeat (compose/panel_width.h,
  // compose/row_wrapping.h), so their rows are the planner's.
  return Json{{"panel_height", kScreenPanelHeight}, {"gutter", kScreenGutter},
              {"min_aspect", kMinPanelAspect},      {"max_aspect", kMaxPanelAspect},
              {"min_row_scale", kMinRowScale},      {"max_row_stretch", kMaxRowStretch}};
}

Json tree_nodes_json(const SnapshotTree& tree, std::span<const Scene2D> scenes) {
  Json nodes = Json::array();
  for (std::size_t i = 0; i < tree.nodes.size(); ++i) {
    const SnapshotNode& node = tree.nodes[i];
    const Snapshot& s = node.snapshot;
    nodes.push_back(
        Json{{"f", s.range.first},
             {"l", s.range.last},
             {"c", node.is_leaf() ? Json(nullptr) : Json{node.children[0], node.children[1]}},
             {"p", node.parent},
             {"x", node.complexity ? Json(rounded(*node.complexity, 4)) : Json(nullptr)},
             {"v", Json{rounded(s.view_direction.x(), 3), rounded(s.view_direction.y(), 3),
                        rounded(s.view_direction.z(), 3)}},
             {"a", rounded(node.aspect, 4)},
             {"s", compact_scene(scenes[i], s)}});
  }
  return nodes;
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

std::string embedded_json(const Json& json) {
  return script_safe_json(json.dump(-1, ' ', false, Json::error_handler_t::replace));
}

std::string filled_template(std::string_view page_template,
                            std::span<const std::pair<std::string_view, std::string_view>> texts) {
  std::size_t extra = 0;
  for (const auto& [marker, text] : texts) extra += text.size();
  std::string page;
  page.reserve(page_template.size() + extra);
  std::size_t at = 0;
  while (at < page_template.size()) {
    std::size_t next = std::string_view::npos;
    std::size_t which = 0;
    for (std::size_t i = 0; i < texts.size(); ++i) {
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
    page += texts[which].second;
    at = next + texts[which].first.size();
  }
  return page;
}

}  // namespace dyncomic
