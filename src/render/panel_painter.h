// Drawing one panel: the snapshot picture of a duration (§4, Fig. 1 of the paper).
#pragma once

#include <Eigen/Core>
#include <cairo.h>

#include "dyncomic/layout/comic_template.h"
#include "dyncomic/page/rect.h"
#include "dyncomic/snapshot/scene2d.h"

namespace dyncomic {

// Picture units (x right, y down) → page points: uniform scale, the
// picture centred in the rectangle.
struct SceneTransform {
  double scale = 1;  // points per scene unit
  Eigen::Vector2d scene_center = Eigen::Vector2d::Zero();
  Eigen::Vector2d page_center = Eigen::Vector2d::Zero();

  Eigen::Vector2d apply(const Eigen::Vector2d& p) const {
    return {page_center.x() + (p.x() - scene_center.x()) * scale,
            page_center.y() + (p.y() - scene_center.y()) * scale};
  }
};

// The largest uniform scale that puts the picture inside `area`.
SceneTransform fit_scene(const Scene2D& scene, const Rect& area);

// Paints `scene` into `panel` (page points) in the look of `look`: the
// panel's fill, a ground line or shadows, the key poses as stick figures
// of every subject (round-capped limbs drawn far to near, left limbs a
// lighter tone, head discs with a nose tick; earlier poses lighter, a halo
// of the fill keeping overlaps apart), the two
// trajectories in the template's colours with their direction cue (taper
// from thin to full, arrowhead at the end, a dot at the start), and the
// frame. Everything is vector and clipped to the panel.
void paint_panel(cairo_t* cr, const Scene2D& scene, const Rect& panel, const ComicTemplate& look);

// The panel's outline (square or rounded as the template says) as the
// current path.
void panel_path(cairo_t* cr, const Rect& panel, const ComicTemplate& look);

}  // namespace dyncomic
