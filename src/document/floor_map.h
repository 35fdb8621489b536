// Floor maps on comic pages: where the body goes, seen from above, each
// panel's stretch numbered (docs/layout-format.md, <floor-map>).
#pragma once

#include <cstdint>
#include <span>

#include "dyncomic/document/comic_document.h"
#include "dyncomic/layout/layout.h"
#include "dyncomic/motion/poses.h"
#include "dyncomic/snapshot/floor_path.h"

namespace dyncomic {

// `--floor-map`: always, never, or where the body travels.
enum class FloorMapMode : std::uint8_t { kOff, kOn, kAuto };

// Whether the pages of a comic of these poses on `layout` show floor maps:
// kAuto where the layout has a place for one and the body's path travels
// (path_travels). `root` is the tree's root snapshot. Throws
// RequestError ("floor_map") for kOn on a layout without a place for one.
bool shows_floor_map(FloorMapMode mode, const Layout& layout, const Poses& poses,
                     const BodyModel& body, const Snapshot& root);

// The geometry to plan pages with floor maps on: the header band as tall as
// the map's box (the rows start below it).
PageGeometry geometry_with_floor_map(const PageGeometry& geometry, const Layout& layout);

// One page's map in `box`: the subjects' `paths` (floor_path, one per
// subject) fitted into it together, the stretch of each of `panels` (frame
// range and number) over each path, the numbers on the first path (the
// caller puts the subject that travels most first) where they do not
// collide. `origin` names the text's source in errors.
struct NumberedPanel {
  FrameRange frames;
  int number = 0;
};
FloorMap make_floor_map(std::span<const FloorPath> paths, std::span<const NumberedPanel> panels,
                        const Rect& box, const TextOrigin& origin);

// Every subject's floor_path, the one that travels farthest first.
std::vector<FloorPath> subject_floor_paths(const Poses& poses, const BodyModel& body,
                                           const Snapshot& root);

// Space between the floor map's box and the header's text, points.
inline constexpr double kFloorMapGap = 6;

}  // namespace dyncomic
