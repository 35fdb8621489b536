#include "dyncomic/render/panel_painter.h"

#include <cmath>

#include <gtest/gtest.h>

#include "dyncomic/layout/resources.h"

#include "synthetic_scene.h"

namespace dyncomic {
namespace {

// Paints `scene` into a 200 × 100 pt panel at (20, 10) of a 240 × 120 pt
// canvas, four pixels a point, on a transparent ground.
class PanelImage {
 public:
  PanelImage(const Scene2D& scene, const ComicTemplate& look) : look_(look) {
    surface_ = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 240 * kScale, 120 * kScale);
    cairo_t* cr = cairo_create(surface_);
    cairo_scale(cr, kScale, kScale);
    paint_panel(cr, scene, kPanel, look);
    cairo_destroy(cr);
    cairo_surface_flush(surface_);
    transform_ = fit_scene(scene, {kPanel.x + look.panel.padding + look.panel.frame_width / 2,
                                   kPanel.y + look.panel.padding + look.panel.frame_width / 2,
                                   kPanel.w - 2 * look.panel.padding - look.panel.frame_width,
                                   kPanel.h - 2 * look.panel.padding - look.panel.frame_width});
  }
  ~PanelImage() { cairo_surface_destroy(surface_); }

  // The pixel at page point p: {r, g, b, a} in [0, 1] (premultiplied undone).
  Color at(const Eigen::Vector2d& p) const {
    const int x = static_cast<int>(p.x() * kScale), y = static_cast<int>(p.y() * kScale);
    const unsigned char* data = cairo_image_surface_get_data(surface_);
    const unsigned char* px = data + y * cairo_image_surface_get_stride(surface_) + 4 * x;
    const double a = px[3] / 255.0;
    if (a == 0) return {0, 0, 0, 0};
    return {px[2] / 255.0 / a, px[1] / 255.0 / a, px[0] / 255.0 / a, a};
  }
  Color at_scene(const Eigen::Vector2d& p) const { return at(transform_.apply(p)); }

  // Pixels within `tolerance` of colour `c`, anywhere.
  int count_near(const Color& c, double tolerance = 0.12) const {
    int n = 0;
    for (int y = 0; y < 120 * kScale; ++y)
      for (int x = 0; x < 240 * kScale; ++x) {
        const Color p = at({(x + 0.5) / kScale, (y + 0.5) / kScale});
        if (p.a > 0.9 && std::abs(p.r - c.r) < tolerance && std::abs(p.g - c.g) < tolerance &&
            std::abs(p.b - c.b) < tolerance)
          ++n;
      }
    return n;
  }

  static constexpr int kScale = 4;
  static constexpr Rect kPanel{20, 10, 200, 100};

 private:
  const ComicTemplate& look_;
  cairo_surface_t* surface_;
  SceneTransform transform_;
};

ComicTemplate plain_look() {
  ComicTemplate look;
  look.panel.fill = {1, 1, 1, 1};
  look.panel.frame_color = {0, 0, 0, 1};
  look.panel.frame_width = 1;
  look.figure.color = {0, 0, 0, 1};
  look.trajectories[0].color = {0.9, 0.1, 0.1, 1};
  look.trajectories[1].color = {0.1, 0.2, 0.9, 1};
  look.ground = {GroundStyle::kLine, {0.5, 0.5, 0.5, 1}, 1.0};
  return look;
}

TEST(PaintPanel, NothingOutsideThePanel) {
  const ComicTemplate look = plain_look();
  // A scene whose drawing would reach beyond its bounds (a long ground line).
  const PanelImage image(testing::walking_scene(), look);
  for (double x = 0; x < 240; x += 2) {
    EXPECT_EQ(image.at({x, 5}).a, 0) << x;
    EXPECT_EQ(image.at({x, 115}).a, 0) << x;
  }
  for (double y = 0; y < 120; y += 2) {
    EXPECT_EQ(image.at({15, y}).a, 0) << y;
    EXPECT_EQ(image.at({225, y}).a, 0) << y;
  }
  // The frame is on the panel's edge, inside it.
  EXPECT_LT(luminance(image.at({120, 10.4})), 0.2);
  EXPECT_LT(luminance(image.at({20.4, 60})), 0.2);
}

// Earlier key poses are lighter (§3.6 "ghosted"); the latest at full strength.
TEST(PaintPanel, GhostsEarlierPoses) {
  const ComicTemplate look = plain_look();
  const Scene2D scene = testing::walking_scene(120, 3);
  const PanelImage image(scene, look);
  std::vector<double> heads;
  for (const Scene2D::KeyPose& pose : scene.subjects[0].key_poses)
    heads.push_back(luminance(image.at_scene(pose.head->centre)));
  ASSERT_EQ(heads.size(), 3u);
  EXPECT_LT(heads[2], 0.05);  // black
  EXPECT_GT(heads[1], heads[2] + 0.2);
  EXPECT_GT(heads[0], heads[1] + 0.2);
  EXPECT_LT(heads[0], 0.95);  // still visible
}

// Both trajectories appear, each in its own colour, and the ground line.
TEST(PaintPanel, TwoTrajectoryColoursAndGround) {
  const ComicTemplate look = plain_look();
  const PanelImage image(testing::walking_scene(), look);
  EXPECT_GT(image.count_near(look.trajectories[0].color), 400);
  EXPECT_GT(image.count_near(look.trajectories[1].color), 400);
  EXPECT_GT(image.count_near(look.ground.color, 0.08), 200);
}

// Views from above: no ground, small figures, still drawn and inside.
TEST(PaintPanel, TopView) {
  const ComicTemplate look = plain_look();
  const PanelImage image(testing::top_view_scene(), look);
  // (Only antialiased edge pixels of black on white come near its grey.)
  EXPECT_LT(image.count_near(look.ground.color, 0.03), 30);
  EXPECT_GT(image.count_near(look.trajectories[0].color), 300);
  EXPECT_GT(image.count_near(look.figure.color, 0.1), 100);
}

TEST(FitScene, CentresUniformly) {
  Scene2D scene;
  scene.size = {4, 1};
  const SceneTransform t = fit_scene(scene, {10, 20, 100, 100});
  EXPECT_DOUBLE_EQ(t.scale, 25);
  const Eigen::Vector2d a = t.apply({0, 0}), b = t.apply({4, 1});
  EXPECT_DOUBLE_EQ(a.x(), 10);
  EXPECT_DOUBLE_EQ(b.x(), 110);
  EXPECT_DOUBLE_EQ(a.y(), 57.5);  // picture and page both y down
  EXPECT_DOUBLE_EQ(b.y(), 82.5);
}

}  // namespace
}  // namespace dyncomic
