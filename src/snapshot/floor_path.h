// Where the body goes: its path on the floor seen from above, for the floor
// map of a comic's pages (docs/method.md, "Floor map").
#pragma once

#include <vector>

#include <Eigen/Core>

#include "dyncomic/motion/poses.h"
#include "dyncomic/snapshot/body_model.h"
#include "dyncomic/snapshot/snapshot.h"

namespace dyncomic {

// The body centre's path on the floor (the weighted mean of the body
// points of `subject`, or of all subjects for -1, its height dropped), in picture units (scene2d.h:
// a thousandth of the body height), seen from straight above the way the whole motion's view `root`
// looks at it: x to the right of that view, y down the map towards its camera, so a travel that
// reads left to right in the panels reads left to right on the map. A point every
// kFloorPathStepSeconds (the first and the last frame always), none nearer
// than kFloorPathMinSpacing to the one before (a figure on the spot is a
// few points).
struct FloorPath {
  std::vector<Eigen::Vector2d> points;
  std::vector<int> frames;  // per point, ascending
};
FloorPath floor_path(const Poses& poses, const BodyModel& body, const Snapshot& root,
                     int subject = -1);

// Whether a path travels: its farthest point from its start at least
// kFloorMapMinTravelFraction of the body height away. What `--floor-map
// auto` shows a map for: a walk, straight or turning, a run, a dance that
// wanders; not a figure on the spot (a bow, a wave, a kick). (Bandai-1's
// walk-left and walk-right clips walk straight, in other directions than
// its walks: their heading changes by 4–20°.)
bool path_travels(const FloorPath& path);

inline constexpr double kFloorPathStepSeconds = 1.0 / 15;
inline constexpr double kFloorPathMinSpacing = 5;  // picture units: 0.5% of the body height
// A body height: two steps; a figure on the spot sways a tenth of that.
inline constexpr double kFloorMapMinTravelFraction = 1.0;

}  // namespace dyncomic
