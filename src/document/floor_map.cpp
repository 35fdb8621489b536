#include "dyncomic/document/floor_map.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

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

// The number of a stretch at its middle, to the left of where it goes;
// none where it would cover a number already `taken`.
std::optional<PlacedText> label_of(const std::vector<Eigen::Vector2d>& points, int number,
                                   const Rect& box, const TextOrigin& origin,
                                   std::vector<Rect>& taken) {
  double length = 0;
  for (std::size_t i = 1; i < points.size(); ++i) length += (points[i] - points[i - 1]).norm();
  Eigen::Vector2d middle = points.front(), along(1, 0);
  double walked = 0;
  for (std::size_t i = 1; i < points.size(); ++i) {
    const Eigen::Vector2d d = points[i] - points[i - 1];
    if (walked + d.norm() >= length / 2 && d.norm() > 0) {
      middle = points[i - 1] + d * ((length / 2 - walked) / d.norm());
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
  if (std::any_of(taken.begin(), taken.end(), [&](const Rect& r) { return overlaps(r, label); }))
    return std::nullopt;
  taken.push_back(label);
  return PlacedText{std::to_string(number), label, FontRole::kCaption, TextAlign::kCenter,
                    VerticalAlign::kMiddle, origin};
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
      if (!placed) return false;
      for (const FloorPath& path : subject_floor_paths(poses, body, root))
        if (path_travels(path)) return true;
      return false;
  }
  return false;
}

PageGeometry geometry_with_floor_map(const PageGeometry& geometry, const Layout& layout) {
  PageGeometry g = geometry;
  if (layout.floor_map.position == FloorMapPlace::Position::kHeader)
    g.header_height = std::max(g.header_height, layout.floor_map.height);
  return g;
}

std::vector<FloorPath> subject_floor_paths(const Poses& poses, const BodyModel& body,
                                           const Snapshot& root) {
  std::vector<FloorPath> paths;
  std::vector<double> reach;
  for (int s = 0; s < body.subject_count; ++s) {
    paths.push_back(floor_path(poses, body, root, s));
    double farthest = 0;
    for (const auto& p : paths.back().points)
      farthest = std::max(farthest, (p - paths.back().points.front()).norm());
    reach.push_back(farthest);
  }
  std::vector<std::size_t> order(paths.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return reach[a] > reach[b]; });
  std::vector<FloorPath> sorted;
  for (std::size_t k : order) sorted.push_back(std::move(paths[k]));
  return sorted;
}

FloorMap make_floor_map(std::span<const FloorPath> paths, std::span<const NumberedPanel> panels,
                        const Rect& box, const TextOrigin& origin) {
  FloorMap map;
  map.box = box;
  std::vector<Eigen::Vector2d> all;
  for (const FloorPath& path : paths) all.insert(all.end(), path.points.begin(), path.points.end());
  if (all.empty()) return map;
  const Fit fit = fit_into(all, box);
  std::vector<Rect> taken;
  for (std::size_t s = 0; s < paths.size(); ++s) {
    const FloorPath& path = paths[s];
    std::vector<Eigen::Vector2d> page_path;
    for (const auto& p : path.points) page_path.push_back(fit.apply(p));
    for (const NumberedPanel& panel : panels) {
      FloorMap::Stretch stretch;
      stretch.path = static_cast<int>(s);
      // The path's points within the panel's frames, from the last point
      // before them so the stretches join.
      const auto first =
          std::lower_bound(path.frames.begin(), path.frames.end(), panel.frames.first);
      const auto from = first == path.frames.begin() ? first : first - 1;
      for (auto it = from; it != path.frames.end() && *it <= panel.frames.last; ++it)
        stretch.points.push_back(page_path[static_cast<std::size_t>(it - path.frames.begin())]);
      if (stretch.points.empty()) continue;
      if (s == 0) stretch.label = label_of(stretch.points, panel.number, box, origin, taken);
      map.stretches.push_back(std::move(stretch));
    }
    map.paths.push_back(std::move(page_path));
  }
  return map;
}

}  // namespace dyncomic
