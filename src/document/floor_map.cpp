#include "dyncomic/document/floor_map.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "dyncomic/common/error.h"

namespace dyncomic {
namespace {

// Inside the box: room for the numbers beside the path, points.
constexpr double kFloorMapPadding = 7;
// A number's box, points: two digits of a 7-pt caption font.
constexpr double kLabelWidth = 12, kLabelHeight = 8;
// A number sits this far to the left of its stretch's middle (points).
constexpr double kLabelOffset = 5;
// The smallest extent the map shows, picture units (a body height): a
// figure that barely moves is drawn at the scale of a step, not blown up.
constexpr double kMinMapExtent = 1000;

struct Fit {
  double scale = 1;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero(), page = Eigen::Vector2d::Zero();
  Eigen::Vector2d apply(const Eigen::Vector2d& p) const { return page + (p - centre) * scale; }
};

Fit fit_into(const std::vector<Eigen::Vector2d>& points, const Rect& box) {
  Eigen::Vector2d low = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d high = -low;
  for (const auto& p : points) low = low.cwiseMin(p), high = high.cwiseMax(p);
  Fit fit;
  fit.centre = (low + high) / 2;
  const Eigen::Vector2d extent = (high - low).cwiseMax(Eigen::Vector2d::Constant(kMinMapExtent));
  const double w = std::max(box.w - 2 * kFloorMapPadding, 1.0);
  const double h = std::max(box.h - 2 * kFloorMapPadding, 1.0);
  fit.scale = std::min(w / extent.x(), h / extent.y());
  fit.page = {box.x + box.w / 2, box.y + box.h / 2};
  return fit;
}

bool overlaps(const Rect& a, const Rect& b) {
  return a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h;
}

}  // namespace

bool shows_floor_map(FloorMapMode mode, const Layout& layout, const Poses& poses,
                     const BodyModel& body, const Snapshot& root) {
  const bool placed = layout.floor_map.position != FloorMapPlace::Position::kNone;
  switch (mode) {
    case FloorMapMode::kOff:
      return false;
    case FloorMapMode::kOn:
      if (!placed)
        throw RequestError("floor_map", "on",
                           "the layout '" + layout.name +
                               "' has no place for a floor map (a <floor-map> element)");
      return true;
    case FloorMapMode::kAuto:
      return placed && path_travels(floor_path(poses, body, root));
  }
  return false;
}

PageGeometry geometry_with_floor_map(const PageGeometry& geometry, const Layout& layout) {
  PageGeometry g = geometry;
  if (layout.floor_map.position == FloorMapPlace::Position::kHeader)
    g.header_height = std::max(g.header_height, layout.floor_map.height);
  return g;
}

FloorMap make_floor_map(const FloorPath& path, std::span<const NumberedPanel> panels,
                        const Rect& box, const TextOrigin& origin) {
  FloorMap map;
  map.box = box;
  if (path.points.empty()) return map;
  const Fit fit = fit_into(path.points, box);
  for (const auto& p : path.points) map.path.push_back(fit.apply(p));
  std::vector<Rect> taken;
  for (std::size_t k = 0; k < panels.size(); ++k) {
    const NumberedPanel& panel = panels[k];
    FloorMap::Stretch stretch;
    // The path's points within the panel's frames, from the last point
    // before them so the stretches join.
    const auto first = std::lower_bound(path.frames.begin(), path.frames.end(), panel.frames.first);
    auto from = first == path.frames.begin() ? first : first - 1;
    for (auto it = from; it != path.frames.end() && *it <= panel.frames.last; ++it)
      stretch.points.push_back(map.path[static_cast<std::size_t>(it - path.frames.begin())]);
    if (stretch.points.empty()) continue;
    // The number at the stretch's middle, to the left of where it goes.
    double length = 0;
    for (std::size_t i = 1; i < stretch.points.size(); ++i)
      length += (stretch.points[i] - stretch.points[i - 1]).norm();
    Eigen::Vector2d middle = stretch.points.front(), along(1, 0);
    double walked = 0;
    for (std::size_t i = 1; i < stretch.points.size(); ++i) {
      const Eigen::Vector2d d = stretch.points[i] - stretch.points[i - 1];
      if (walked + d.norm() >= length / 2 && d.norm() > 0) {
        middle = stretch.points[i - 1] + d * ((length / 2 - walked) / d.norm());
        along = d.normalized();
        break;
      }
      walked += d.norm();
    }
    const Eigen::Vector2d left(along.y(), -along.x());  // page y down: left of the heading
    const Eigen::Vector2d at = middle + left * kLabelOffset;
    Rect label{at.x() - kLabelWidth / 2, at.y() - kLabelHeight / 2, kLabelWidth, kLabelHeight};
    label.x = std::clamp(label.x, box.x + 1, box.x + box.w - kLabelWidth - 1);
    label.y = std::clamp(label.y, box.y + 1, box.y + box.h - kLabelHeight - 1);
    const bool clear =
        std::none_of(taken.begin(), taken.end(), [&](const Rect& r) { return overlaps(r, label); });
    if (clear) {
      taken.push_back(label);
      stretch.label =
          PlacedText{std::to_string(panel.number), label, FontRole::kCaption, TextAlign::kCenter,
                     VerticalAlign::kMiddle,       origin};
    }
    map.stretches.push_back(std::move(stretch));
  }
  return map;
}

}  // namespace dyncomic
