#include "dyncomic/render/panel_painter.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "dyncomic/render/polyline.h"

namespace dyncomic {
namespace {

// Limbs are at most this fraction of the figure's size thick, so the
// template's width reads well on a full-height figure yet does not blot out
// a small one (a bird's-eye view of a long walk, §4.3). Calibrated by eye:
// 2.2 pt limbs on a 95 pt figure look like a comic's.
constexpr double kMaxLimbWidthPerFigure = 0.03;
// Thinnest limb drawn, points: below this a printed line breaks up.
constexpr double kMinLimbWidth = 0.35;
// Page tolerance of trajectory simplification, points: a tenth of a point
// is below what a 1200 dpi printer resolves well (0.06 pt per dot is finer,
// but nothing of the curve's shape changes at this scale).
constexpr double kSimplifyTolerance = 0.1;
// Trajectory taper: starts at this fraction of the full width and widens
// over this many stretches of equal length.
constexpr double kTaperStart = 0.3;
constexpr int kTaperSteps = 8;
// Arrowhead: half its width relative to its length.
constexpr double kArrowHalfWidth = 0.42;
// The halo drawn under trajectories, points on each side.
constexpr double kTrajectoryHalo = 0.7;
// Shadow ellipses: height relative to width; half as wide as the pose is
// across, plus a tenth of it on each side, and never narrower than
// kMinShadowRadius (points), so a figure seen end-on still stands on one.
constexpr double kShadowFlatness = 0.16;
constexpr double kShadowRadiusPerPoseWidth = 0.55;
constexpr double kMinShadowRadius = 2.0;
// A trajectory shorter than this many line widths is a point (the joint
// stays put): drawn as a dot of kStillDotRadius line widths.
constexpr double kStillPathWidths = 2.0;
constexpr double kStillDotRadius = 1.6;
// The arrowhead takes at most this fraction of its path, so a short stroke
// keeps some line before the head; the line runs on under the head for
// kArrowOverlap of its length, so no gap shows at the head's base.
constexpr double kArrowMaxPathFraction = 0.45;
constexpr double kArrowOverlap = 0.25;
// The dot at the start of a trajectory, in line widths: smaller on a
// tapered line, whose start is thin.
constexpr double kStartDotRadiusTapered = 0.9;
constexpr double kStartDotRadius = 1.1;
// Arrowheads shrink with the panel: never longer than its height over this.
constexpr double kPanelHeightsPerCue = 3;

void set_color(cairo_t* cr, const Color& c) { cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a); }

void move_line(cairo_t* cr, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  cairo_move_to(cr, a.x(), a.y());
  cairo_line_to(cr, b.x(), b.y());
}

void rounded_rect(cairo_t* cr, const Rect& r, double radius) {
  radius = std::min({radius, r.w / 2, r.h / 2});
  if (radius <= 0) {
    cairo_rectangle(cr, r.x, r.y, r.w, r.h);
    return;
  }
  constexpr double kQuarter = std::numbers::pi / 2;
  cairo_new_sub_path(cr);
  cairo_arc(cr, r.x + r.w - radius, r.y + radius, radius, -kQuarter, 0);
  cairo_arc(cr, r.x + r.w - radius, r.y + r.h - radius, radius, 0, kQuarter);
  cairo_arc(cr, r.x + radius, r.y + r.h - radius, radius, kQuarter, 2 * kQuarter);
  cairo_arc(cr, r.x + radius, r.y + radius, radius, 2 * kQuarter, 3 * kQuarter);
  cairo_close_path(cr);
}

Rect inset(const Rect& r, double by) {
  const double dx = std::min(by, r.w / 2), dy = std::min(by, r.h / 2);
  return {r.x + dx, r.y + dy, r.w - 2 * dx, r.h - 2 * dy};
}

struct PoseBox {
  Eigen::Vector2d min, max;  // page points
};

PoseBox pose_box(const Scene2D::KeyPose& pose, const SceneTransform& to_page) {
  PoseBox box{Eigen::Vector2d::Constant(1e300), Eigen::Vector2d::Constant(-1e300)};
  const auto add = [&](const Eigen::Vector2d& p) {
    box.min = box.min.cwiseMin(p);
    box.max = box.max.cwiseMax(p);
  };
  for (const Scene2D::Bone& bone : pose.bones) {
    add(to_page.apply(bone.from));
    add(to_page.apply(bone.to));
  }
  if (pose.head) {
    const Eigen::Vector2d c = to_page.apply(pose.head->centre);
    const double r = pose.head->radius * to_page.scale;
    add(c - Eigen::Vector2d(r, r));
    add(c + Eigen::Vector2d(r, r));
  }
  return box;
}

// Strength of a key pose `ghost` poses before the latest of `count`: the
// latest at full strength, the earliest at the template's lightest (§3.6:
// older poses lighter).
double ghost_strength(int ghost, int count, double lightest) {
  if (count <= 1) return 1.0;
  return 1.0 - (1.0 - lightest) * static_cast<double>(ghost) / static_cast<double>(count - 1);
}

// The colour of a bone on `side` (the template's, figure_colors).
const Color& side_color(const FigureColors& colors, BodySide side) {
  switch (side) {
    case BodySide::kLeft:
      return colors.left;
    case BodySide::kRight:
      return colors.right;
    case BodySide::kCentre:
      break;
  }
  return colors.centre;
}
// The nose tick's width relative to the limbs'.
constexpr double kNoseWidthFactor = 0.8;

void paint_pose(cairo_t* cr, const Scene2D::KeyPose& pose, const SceneTransform& to_page,
                const ComicTemplate& look, const FigureColors& figure, double strength,
                double limb_width, double halo) {
  const Color& fill = look.panel.fill;
  // Older poses are mixed towards the fill (ghosts).
  const FigureColors colors{mix(fill, figure.centre, strength), mix(fill, figure.left, strength),
                            mix(fill, figure.right, strength)};
  const Color& color = colors.centre;
  const double head_radius =
      pose.head ? pose.head->radius * to_page.scale * look.figure.head_scale : 0;
  const Eigen::Vector2d head =
      pose.head ? to_page.apply(pose.head->centre) : Eigen::Vector2d::Zero();
  const Eigen::Vector2d nose = pose.head ? to_page.apply(pose.head->nose) : head;
  const Eigen::Vector2d nose_tip =
      (nose - head).norm() > 0 ? Eigen::Vector2d(head + (nose - head) * look.figure.head_scale)
                               : head;

  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  // The halo of the whole figure first: it parts this pose from the ones
  // under it and from the trajectories, but not from itself.
  if (halo > 0) {
    set_color(cr, fill);
    cairo_set_line_width(cr, limb_width + 2 * halo);
    for (const Scene2D::Bone& bone : pose.bones)
      move_line(cr, to_page.apply(bone.from), to_page.apply(bone.to));
    if (head_radius > 0 && nose_tip != head) move_line(cr, head, nose_tip);
    cairo_stroke(cr);
    if (head_radius > 0) {
      cairo_arc(cr, head.x(), head.y(), head_radius + halo, 0, 2 * std::numbers::pi);
      cairo_fill(cr);
    }
  }
  // Bones come far to near: nearer limbs cross over farther ones. A
  // template may also fade the far side (by depth) towards the fill.
  double near = -1e300, far = 1e300;
  for (const Scene2D::Bone& bone : pose.bones) {
    near = std::max(near, bone.depth);
    far = std::min(far, bone.depth);
  }
  const double depth_span = near - far;
  cairo_set_line_width(cr, limb_width);
  for (const Scene2D::Bone& bone : pose.bones) {
    const double farness = depth_span > 0 ? (near - bone.depth) / depth_span : 0;
    set_color(cr, mix(side_color(colors, bone.side), fill, look.figure.far_side_fade * farness));
    move_line(cr, to_page.apply(bone.from), to_page.apply(bone.to));
    cairo_stroke(cr);
  }
  if (head_radius > 0) {
    set_color(cr, color);
    if (nose_tip != head) {
      cairo_set_line_width(cr, limb_width * kNoseWidthFactor);
      move_line(cr, head, nose_tip);
      cairo_stroke(cr);
    }
    cairo_arc(cr, head.x(), head.y(), head_radius, 0, 2 * std::numbers::pi);
    cairo_fill(cr);
  }
}

struct GhostBox {
  PoseBox box;
  double strength = 1;
};

void paint_ground(cairo_t* cr, const Scene2D& scene, const SceneTransform& to_page,
                  const Rect& inner, const ComicTemplate& look,
                  const std::vector<GhostBox>& boxes) {
  if (!scene.floor_y || look.ground.style == GroundStyle::kNone) return;
  const double y = to_page.apply({0, *scene.floor_y}).y();
  if (look.ground.style == GroundStyle::kLine) {
    set_color(cr, look.ground.color);
    cairo_set_line_width(cr, look.ground.width);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
    cairo_move_to(cr, inner.x, y);
    cairo_line_to(cr, inner.x + inner.w, y);
    cairo_stroke(cr);
    return;
  }
  // Shadows: a flat ellipse under each key pose, lighter for earlier poses.
  for (const GhostBox& ghost : boxes) {
    const PoseBox& box = ghost.box;
    if (box.min.x() > box.max.x()) continue;
    const double rx =
        std::max((box.max.x() - box.min.x()) * kShadowRadiusPerPoseWidth, kMinShadowRadius);
    const double ry = rx * kShadowFlatness;
    const double strength = ghost.strength;
    set_color(cr, mix(look.panel.fill, look.ground.color, strength));
    cairo_save(cr);
    cairo_translate(cr, (box.min.x() + box.max.x()) / 2, y);
    cairo_scale(cr, rx, ry);
    cairo_arc(cr, 0, 0, 1, 0, 2 * std::numbers::pi);
    cairo_restore(cr);
    cairo_fill(cr);
  }
}

// The point `distance` back from the polyline's end, and the index of the
// first vertex after it.
std::pair<Eigen::Vector2d, std::size_t> point_back_from_end(
    const std::vector<Eigen::Vector2d>& line, double distance) {
  for (std::size_t i = line.size() - 1; i > 0; --i) {
    const double segment = (line[i] - line[i - 1]).norm();
    if (segment >= distance && segment > 0) {
      return {line[i] + (line[i - 1] - line[i]) * (distance / segment), i};
    }
    distance -= segment;
  }
  return {line.front(), 1};
}

void stroke_polyline(cairo_t* cr, const std::vector<Eigen::Vector2d>& line) {
  cairo_move_to(cr, line.front().x(), line.front().y());
  for (std::size_t i = 1; i < line.size(); ++i) cairo_line_to(cr, line[i].x(), line[i].y());
  cairo_stroke(cr);
}

// Splits `line` into `steps` pieces of equal length (sharing end points).
std::vector<std::vector<Eigen::Vector2d>> split_by_length(const std::vector<Eigen::Vector2d>& line,
                                                          int steps) {
  const double total = polyline_length(line);
  std::vector<std::vector<Eigen::Vector2d>> pieces(static_cast<std::size_t>(steps));
  double walked = 0;
  std::size_t piece = 0;
  pieces[0].push_back(line.front());
  for (std::size_t i = 1; i < line.size(); ++i) {
    Eigen::Vector2d from = line[i - 1];
    double segment = (line[i] - from).norm();
    while (piece + 1 < pieces.size() &&
           walked + segment >= total * static_cast<double>(piece + 1) / steps) {
      const double t = (total * static_cast<double>(piece + 1) / steps - walked) / segment;
      const Eigen::Vector2d cut = from + (line[i] - from) * t;
      pieces[piece].push_back(cut);
      ++piece;
      pieces[piece].push_back(cut);
      walked += (cut - from).norm();
      segment = (line[i] - cut).norm();
      from = cut;
    }
    pieces[piece].push_back(line[i]);
    walked += segment;
  }
  return pieces;
}

void paint_trajectory(cairo_t* cr, const Scene2D::Trajectory& trajectory,
                      const SceneTransform& to_page, const TrajectoryStyle& style,
                      const ComicTemplate& look, double cue_scale) {
  if (trajectory.points.empty()) return;
  std::vector<Eigen::Vector2d> page;
  page.reserve(trajectory.points.size());
  for (const Eigen::Vector2d& p : trajectory.points) page.push_back(to_page.apply(p));
  std::vector<Eigen::Vector2d> line = simplify_polyline(page, kSimplifyTolerance);
  const double width = style.width;
  const double length = polyline_length(line);
  const Color& fill = look.panel.fill;
  const bool arrow = look.cue == DirectionCue::kArrow || look.cue == DirectionCue::kArrowAndTaper;
  const bool taper = look.cue == DirectionCue::kTaper || look.cue == DirectionCue::kArrowAndTaper;
  const double arrow_length = std::min(look.cue_size * cue_scale, length * kArrowMaxPathFraction);

  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  // A point-like path (standing still): a dot says "stays here".
  if (!trajectory.arrow || length < kStillPathWidths * width) {
    set_color(cr, fill);
    cairo_arc(cr, line.back().x(), line.back().y(), width * kStillDotRadius + kTrajectoryHalo, 0,
              2 * std::numbers::pi);
    cairo_fill(cr);
    set_color(cr, style.color);
    cairo_arc(cr, line.back().x(), line.back().y(), width * kStillDotRadius, 0,
              2 * std::numbers::pi);
    cairo_fill(cr);
    return;
  }
  // The arrowhead replaces the last stretch of the line.
  Eigen::Vector2d tip = line.back(), base = tip;
  if (arrow && arrow_length > width) {
    const auto [back, after] = point_back_from_end(line, arrow_length);
    base = back;
    line.resize(after);
    line.push_back(base + (tip - base) * kArrowOverlap);  // under the arrow's base, no gap
  }
  // Halo under the whole line.
  set_color(cr, fill);
  cairo_set_dash(cr, nullptr, 0, 0);
  cairo_set_line_width(cr, width + 2 * kTrajectoryHalo);
  stroke_polyline(cr, line);

  set_color(cr, style.color);
  if (!style.dash.empty())
    cairo_set_dash(cr, style.dash.data(), static_cast<int>(style.dash.size()), 0);
  if (taper) {
    // Wider with time: thin where the duration starts, full where it ends.
    const auto pieces = split_by_length(line, kTaperSteps);
    double offset = 0;
    for (std::size_t k = 0; k < pieces.size(); ++k) {
      if (pieces[k].size() < 2) continue;
      const double t = static_cast<double>(k + 1) / kTaperSteps;
      cairo_set_line_width(cr, width * (kTaperStart + (1 - kTaperStart) * t));
      if (!style.dash.empty())
        cairo_set_dash(cr, style.dash.data(), static_cast<int>(style.dash.size()), offset);
      stroke_polyline(cr, pieces[k]);
      offset += polyline_length(pieces[k]);
    }
  } else {
    cairo_set_line_width(cr, width);
    stroke_polyline(cr, line);
  }
  cairo_set_dash(cr, nullptr, 0, 0);
  // Start: a small dot, so the line's two ends are told apart even in grey.
  cairo_arc(cr, page.front().x(), page.front().y(),
            width * (taper ? kStartDotRadiusTapered : kStartDotRadius), 0, 2 * std::numbers::pi);
  cairo_fill(cr);
  if (arrow && base != tip) {
    const Eigen::Vector2d along = (tip - base).normalized();
    const Eigen::Vector2d across(-along.y(), along.x());
    const double half = (tip - base).norm() * kArrowHalfWidth;
    const Eigen::Vector2d left = base + across * half, right = base - across * half;
    cairo_move_to(cr, tip.x(), tip.y());
    cairo_line_to(cr, left.x(), left.y());
    cairo_line_to(cr, right.x(), right.y());
    cairo_close_path(cr);
    // The fill's halo around the head too.
    cairo_save(cr);
    set_color(cr, fill);
    cairo_set_line_width(cr, 2 * kTrajectoryHalo);
    cairo_stroke_preserve(cr);
    cairo_restore(cr);
    cairo_fill(cr);
  }
}

}  // namespace

SceneTransform fit_scene(const Scene2D& scene, const Rect& area) {
  SceneTransform t;
  const Eigen::Vector2d size = scene.size.cwiseMax(Eigen::Vector2d::Constant(1e-9));
  t.scale = std::min(area.w / size.x(), area.h / size.y());
  if (!std::isfinite(t.scale) || t.scale <= 0) t.scale = 1;
  t.scene_center = scene.size / 2;
  t.page_center = {area.x + area.w / 2, area.y + area.h / 2};
  return t;
}

void panel_path(cairo_t* cr, const Rect& panel, const ComicTemplate& look) {
  rounded_rect(cr, panel, look.panel.frame == FrameStyle::kRounded ? look.panel.corner_radius : 0);
}

namespace {

// What paint_panel draws inside the panel's clip: ground, key poses,
// trajectories, in the current clip and transformation of `cr`.
void paint_panel_content(cairo_t* cr, const Scene2D& scene, const Rect& panel,
                         const ComicTemplate& look) {
  const Rect inner = inset(panel, look.panel.padding + look.panel.frame_width / 2);
  const SceneTransform to_page = fit_scene(scene, inner);
  // Every subject's key poses, oldest ghosts first, so the latest poses of
  // all subjects lie on top.
  struct Drawn {
    const Scene2D::KeyPose* pose;
    double strength;
    int subject;
  };
  std::vector<Drawn> drawn;
  std::vector<GhostBox> boxes;
  double figure_size = 0;
  for (std::size_t s = 0; s < scene.subjects.size(); ++s) {
    const Scene2D::Subject& subject = scene.subjects[s];
    const int count = static_cast<int>(subject.key_poses.size());
    for (const Scene2D::KeyPose& pose : subject.key_poses) {
      const double strength = ghost_strength(pose.ghost, count, look.figure.ghost_lightest);
      drawn.push_back({&pose, strength, static_cast<int>(s)});
      boxes.push_back({pose_box(pose, to_page), strength});
      const PoseBox& b = boxes.back().box;
      if (b.min.x() <= b.max.x())
        figure_size = std::max({figure_size, b.max.x() - b.min.x(), b.max.y() - b.min.y()});
    }
  }
  std::stable_sort(drawn.begin(), drawn.end(),
                   [](const Drawn& a, const Drawn& b) { return a.pose->ghost > b.pose->ghost; });
  const double limb_width = std::clamp(figure_size * kMaxLimbWidthPerFigure, kMinLimbWidth,
                                       std::max(look.figure.width, kMinLimbWidth));
  const double thinning = limb_width / std::max(look.figure.width, kMinLimbWidth);
  const double halo = look.figure.halo * thinning;

  paint_ground(cr, scene, to_page, inner, look, boxes);
  for (const Drawn& d : drawn) {
    paint_pose(cr, *d.pose, to_page, look, figure_colors(look, d.subject), d.strength, limb_width,
               halo);
  }
  const double cue_scale = std::min(1.0, inner.h / (kPanelHeightsPerCue * look.cue_size));
  std::size_t k = 0;
  for (const Scene2D::Subject& subject : scene.subjects) {
    for (const Scene2D::Trajectory& trajectory : subject.trajectories) {
      paint_trajectory(cr, trajectory, to_page, look.trajectories[std::min<std::size_t>(k, 1)],
                       look, cue_scale);
      ++k;
    }
  }
}

// Whether `p` lies in the rectangle `r` with corners rounded to `radius`.
bool in_rounded_rect(const Eigen::Vector2d& p, const Rect& r, double radius) {
  const Eigen::Vector2d nearest_centre{std::clamp(p.x(), r.x + radius, r.x + r.w - radius),
                                       std::clamp(p.y(), r.y + radius, r.y + r.h - radius)};
  return (p - nearest_centre).norm() <= radius;
}

// Whether all the ink paint_panel_content puts down (Cairo's own extents
// of it, strokes' widths included) lies inside the rounded outline
// `panel` with corners of `radius`: then the panel's rectangle clips it
// exactly as the outline would.
bool content_within_rounded_outline(const Scene2D& scene, const Rect& panel,
                                    const ComicTemplate& look, double radius) {
  cairo_surface_t* recording = cairo_recording_surface_create(CAIRO_CONTENT_COLOR_ALPHA, nullptr);
  cairo_t* cr = cairo_create(recording);
  paint_panel_content(cr, scene, panel, look);
  cairo_destroy(cr);
  double x = 0, y = 0, w = 0, h = 0;
  cairo_recording_surface_ink_extents(recording, &x, &y, &w, &h);
  const bool ok = cairo_surface_status(recording) == CAIRO_STATUS_SUCCESS;
  cairo_surface_destroy(recording);
  if (!ok) return false;
  if (w <= 0 || h <= 0) return true;
  return in_rounded_rect({x, y}, panel, radius) && in_rounded_rect({x + w, y}, panel, radius) &&
         in_rounded_rect({x, y + h}, panel, radius) &&
         in_rounded_rect({x + w, y + h}, panel, radius);
}

}  // namespace

void paint_panel(cairo_t* cr, const Scene2D& scene, const Rect& panel, const ComicTemplate& look) {
  cairo_save(cr);
  panel_path(cr, panel, look);
  set_color(cr, look.panel.fill);
  cairo_fill(cr);
  // The content is clipped to the panel. A curved clip costs dearly in
  // vector output: Cairo narrows the clip to each drawing operation's
  // extents, so the PDF and SVG writers repeat the whole outline with every
  // stroke and fill (two thirds of a page's content with rounded corners).
  // A rectangle that holds an operation is dropped instead, so where the
  // ink stays inside the rounded outline anyway (the usual case: the
  // padding keeps it off the corners) the rectangle clips alike, for free.
  const double radius =
      std::min({look.panel.frame == FrameStyle::kRounded ? look.panel.corner_radius : 0.0,
                panel.w / 2, panel.h / 2});
  if (radius > 0 && content_within_rounded_outline(scene, panel, look, radius)) {
    cairo_rectangle(cr, panel.x, panel.y, panel.w, panel.h);
  } else {
    panel_path(cr, panel, look);
  }
  cairo_clip(cr);
  paint_panel_content(cr, scene, panel, look);
  cairo_restore(cr);

  if (look.panel.frame != FrameStyle::kNone && look.panel.frame_width > 0) {
    cairo_save(cr);
    // The frame's stroke lies inside the panel rectangle, so neighbours
    // never touch across the gutter.
    const Rect stroke = inset(panel, look.panel.frame_width / 2);
    ComicTemplate::Panel p = look.panel;
    rounded_rect(
        cr, stroke,
        p.frame == FrameStyle::kRounded ? std::max(0.0, p.corner_radius - p.frame_width / 2) : 0);
    set_color(cr, p.frame_color);
    cairo_set_line_width(cr, p.frame_width);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_MITER);
    cairo_stroke(cr);
    cairo_restore(cr);
  }
}

}  // namespace dyncomic
