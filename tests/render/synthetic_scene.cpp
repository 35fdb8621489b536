#include "synthetic_scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace dyncomic::testing {
namespace {

using Eigen::Vector2d;

// The sketches below are drawn in y-up units of a 1.7-unit-tall figure;
// this turns one into picture units (scene2d.h: a thousandth of the body
// height, y down from the top-left of [min, max]).
void to_picture(Scene2D& scene, const Vector2d& min, const Vector2d& max) {
  const double k = kPictureUnitsPerBodyHeight / 1.7;
  const auto map = [&](Vector2d& p) { p = Vector2d((p.x() - min.x()) * k, (max.y() - p.y()) * k); };
  for (auto& subject : scene.subjects) {
    for (auto& pose : subject.key_poses) {
      for (auto& bone : pose.bones) {
        map(bone.from);
        map(bone.to);
        bone.depth *= k;
      }
      std::stable_sort(pose.bones.begin(), pose.bones.end(),
                       [](const auto& a, const auto& b) { return a.depth < b.depth; });
      if (pose.head) {
        map(pose.head->centre);
        map(pose.head->nose);
        pose.head->radius *= k;
      }
    }
    for (auto& t : subject.trajectories)
      for (auto& p : t.points) map(p);
    subject.travel = Vector2d(subject.travel.x() * k, -subject.travel.y() * k);
  }
  if (scene.floor_y) scene.floor_y = (max.y() - *scene.floor_y) * k;
  scene.size = (max - min) * k;
}

// A stick figure in the sagittal plane at hip position (x, hip height),
// walking phase `phase` (radians); depth: right side nearer (+).
Scene2D::KeyPose figure(double x, double phase, int frame) {
  Scene2D::KeyPose pose;
  pose.frame = frame;
  const double hip_y = 0.95 + 0.03 * std::cos(2 * phase);
  const Vector2d hip(x, hip_y);
  const Vector2d neck(x + 0.05, hip_y + 0.55);
  const Vector2d head(x + 0.07, hip_y + 0.68);
  const auto limb = [&](Vector2d root, double angle, double bend, double l1, double l2,
                        double depth) {
    const Vector2d knee = root + l1 * Vector2d(std::sin(angle), -std::cos(angle));
    const Vector2d foot = knee + l2 * Vector2d(std::sin(angle - bend), -std::cos(angle - bend));
    // The right side (+ depth) nearer the eye.
    const BodySide side = depth > 0 ? BodySide::kRight : BodySide::kLeft;
    pose.bones.push_back({root, knee, depth, side});
    pose.bones.push_back({knee, foot, depth, side});
    return foot;
  };
  pose.bones.push_back({hip, neck, 0.0, BodySide::kCentre});
  pose.bones.push_back({neck, head - Vector2d(0, 0.1), 0.0, BodySide::kCentre});
  const double swing = 0.45 * std::sin(phase);
  limb(hip, swing, 0.1 + 0.4 * std::max(0.0, std::sin(phase + 1.2)), 0.47, 0.47, 0.1);
  limb(hip, -swing, 0.1 + 0.4 * std::max(0.0, std::sin(phase + 1.2 + std::numbers::pi)), 0.47, 0.47,
       -0.1);
  limb(neck, -0.6 * swing, -0.3, 0.3, 0.28, 0.12);
  limb(neck, 0.6 * swing, -0.3, 0.3, 0.28, -0.12);
  pose.head = Scene2D::Head{head, 0.11, head + Vector2d(0.16, 0)};  // facing right
  return pose;
}

}  // namespace

Scene2D walking_scene(int frames, int poses, double distance, double turn) {
  Scene2D scene;
  scene.subjects.resize(1);
  Scene2D::Subject& subject = scene.subjects[0];
  const auto path_x = [&](double t) { return distance * t; };
  const auto path_y = [&](double t) { return turn * 0.6 * t * t; };
  for (int k = 0; k < 2; ++k) {
    Scene2D::Trajectory& trajectory = subject.trajectories.emplace_back();
    trajectory.joint = k == 0 ? 20 : 4;
    for (int f = 0; f < frames; ++f) {
      const double t = frames > 1 ? static_cast<double>(f) / (frames - 1) : 0;
      const double phase = 2 * std::numbers::pi * 2.5 * t;
      const Vector2d p =
          k == 0 ? Vector2d(path_x(t) + 0.2 * std::sin(phase), 1.0 + 0.06 * std::cos(phase))
                 : Vector2d(path_x(t) + 0.25 * std::sin(phase + 1),
                            0.04 + 0.12 * std::max(0.0, std::sin(phase)));
      trajectory.points.push_back(p + Vector2d(0, path_y(t)));
      trajectory.frames.push_back(f);
    }
  }
  for (int i = 0; i < poses; ++i) {
    const double t = poses > 1 ? static_cast<double>(i) / (poses - 1) : 0.5;
    Scene2D::KeyPose pose =
        figure(path_x(t), 2 * std::numbers::pi * 2.5 * t, static_cast<int>(t * (frames - 1)));
    for (Scene2D::Bone& b : pose.bones) {
      b.from.y() += path_y(t);
      b.to.y() += path_y(t);
    }
    pose.head->centre += Vector2d(0, path_y(t));
    pose.head->nose += Vector2d(0, path_y(t));
    pose.ghost = poses - 1 - i;
    subject.key_poses.push_back(pose);
  }
  subject.travel = Vector2d(distance, path_y(1.0));
  scene.floor_y = turn > 0 ? std::nullopt : std::optional<double>(0.0);
  to_picture(scene, Vector2d(-0.45, -0.1), Vector2d(distance + 0.45, 1.85 + turn * 0.6));
  return scene;
}

Scene2D top_view_scene(int frames) {
  Scene2D scene;
  scene.subjects.resize(1);
  Scene2D::Subject& subject = scene.subjects[0];
  for (int k = 0; k < 2; ++k) {
    auto& trajectory = subject.trajectories.emplace_back();
    for (int f = 0; f < frames; ++f) {
      const double t = static_cast<double>(f) / (frames - 1);
      const double r = 0.5 + 2.0 * t + 0.08 * k;
      const double a = 3 * std::numbers::pi * t;
      trajectory.points.emplace_back(r * std::cos(a), r * std::sin(a));
      trajectory.frames.push_back(f);
    }
  }
  for (int i = 0; i < 3; ++i) {
    const double t = i / 2.0;
    const double r = 0.5 + 2.0 * t, a = 3 * std::numbers::pi * t;
    Scene2D::KeyPose pose;
    pose.frame = static_cast<int>(t * (frames - 1));
    const Vector2d c(r * std::cos(a), r * std::sin(a));
    pose.bones.push_back({c - Vector2d(0.2, 0), c + Vector2d(0.2, 0), 1.0, BodySide::kLeft});
    pose.bones.push_back({c, c + Vector2d(0.1, 0.25), 0.5, BodySide::kRight});
    pose.head = Scene2D::Head{c, 0.1, c};
    pose.ghost = 2 - i;
    subject.key_poses.push_back(pose);
  }
  to_picture(scene, Vector2d(-2.8, -2.8), Vector2d(2.8, 2.8));
  return scene;
}

PageLayout synthetic_plan(const Layout& layout, int panels) {
  PageLayout plan;
  plan.geometry = layout.geometry;
  plan.mode = "panels";
  const PageGeometry& g = layout.geometry;
  const double natural = walking_scene().aspect() * g.panel_height;
  const double row_width = g.content_width();
  const int per_row = std::max(1, static_cast<int>((row_width + g.gutter) / (natural + g.gutter)));
  const double width = (row_width - g.gutter * (per_row - 1)) / per_row;
  const double row_height = g.panel_height + g.caption_height + g.row_gutter;
  int rows_per_page = g.rows_per_page;
  if (rows_per_page <= 0)
    rows_per_page = std::max(1, static_cast<int>((g.content_height() + g.row_gutter) / row_height));
  int placed = 0;
  while (placed < panels) {
    PageLayoutPage page;
    for (int r = 0; r < rows_per_page && placed < panels; ++r) {
      RowLayout row;
      row.y = g.margin_top + g.header_height + r * row_height;
      row.height = g.panel_height;
      row.width = row_width;
      for (int c = 0; c < per_row && placed < panels; ++c, ++placed) {
        PanelPlacement p;
        p.node = placed;
        p.frames = {placed * 120, placed * 120 + 119};
        p.panel = {g.margin_left + c * (width + g.gutter), row.y, width, g.panel_height};
        p.caption = {p.panel.x, row.y + g.panel_height, width, g.caption_height};
        p.natural_width = natural;
        row.panels.push_back(p);
      }
      page.rows.push_back(row);
    }
    plan.pages.push_back(page);
  }
  return plan;
}

ComicDocument synthetic_document(const Layout& layout, const PageLayout& plan,
                                 const std::string& title) {
  std::vector<PanelPage> pages;
  for (const PageLayoutPage& page : plan.pages) {
    PanelPage out;
    out.motion = "synthetic";
    out.file = "synthetic.bvh";
    out.motion_origin = TextOrigin::file("synthetic.bvh");
    for (const RowLayout& row : page.rows) {
      for (const PanelPlacement& p : row.panels) {
        char caption[96];
        std::snprintf(caption, sizeof caption, "frames %d\xE2\x80\x93%d\n%.2f\xE2\x80\x93%.2f s",
                      p.frames.first, p.frames.last, p.frames.first / 120.0,
                      (p.frames.last + 1) / 120.0);
        const Rect box{p.caption.x, p.caption.y + kCaptionGap, p.caption.w,
                       p.caption.h - kCaptionGap};
        out.panels.push_back({p.panel, walking_scene(120, 3, 2.0, p.node % 3 == 2 ? 0.8 : 0.0),
                              PlacedText{caption, box, FontRole::kCaption, std::nullopt,
                                         VerticalAlign::kTop, out.motion_origin}});
      }
    }
    pages.push_back(std::move(out));
  }
  ComicDocument document = document_on_layout(std::move(pages), layout, title);
  document.outline.push_back({title, 0, -1});
  return document;
}

}  // namespace dyncomic::testing
