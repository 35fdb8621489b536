// Drawing one snapshot of a duration (§4): trajectories, key poses, view.
#pragma once

#include <span>

#include "dyncomic/common/frame_range.h"
#include "dyncomic/motion/poses.h"
#include "dyncomic/snapshot/body_analysis.h"
#include "dyncomic/snapshot/scene2d.h"
#include "dyncomic/snapshot/snapshot.h"

namespace dyncomic {

// What every snapshot of one motion shares (§4.2, §4.3). Borrows the body
// analysis and the pool, which must outlive it.
struct SnapshotContext {
  SnapshotContext(const BodyAnalysis& analysis, std::span<const int> pool)
      : body(analysis), key_frame_pool(pool) {}

  const BodyAnalysis& body;             // analyze_body() of the poses
  std::span<const int> key_frame_pool;  // ascending candidate key frames (§4.2)
  // The whole motion's unconstrained view direction n*_entire; every
  // snapshot searches only directions within 90° of it (§4.3).
  Eigen::Vector3d entire_view = Eigen::Vector3d::UnitZ();
  // The screen-up of views from straight above (find_entire_view finds it).
  Eigen::Vector3d top_view_up{0.0, 0.0, -1.0};
  // The pages read right to left (manga order): views are chosen so that
  // travel reads right to left rather than left to right (view_selection.h).
  bool right_to_left = false;
};

// The whole motion's view (§4.3): n*_entire, found without the 90° limit for
// the snapshot of all frames, and the screen-up that views from straight
// above use (top_view_screen_up). Uses context.key_frame_pool and body; its
// views are not used. Throws RequestError for poses that are not
// normalised (require_normalized).
struct EntireView {
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d top_view_up{0.0, 0.0, -1.0};
};
EntireView find_entire_view(const Poses& poses, const SnapshotContext& context);

// The snapshot of `range` (§4.1–4.3). Its view lies within 90° of
// context.entire_view. Throws RequestError for poses that are not
// normalised (require_normalized) and a `range` ("range") outside them.
Snapshot make_snapshot(const Poses& poses, FrameRange range, const SnapshotContext& context);

// The projected picture of a snapshot: what the renderer draws, in picture
// units (scene2d.h: a thousandth of the body height, y down from the
// picture's top-left corner, whole numbers).
//
// Screen axes: up along snapshot.screen_up, right = screen_up ×
// view_direction (to the right for an eye looking along -view_direction),
// centred on the selected components (§4.3: the centre of the bounding box
// of the two trajectories and the key poses). Per subject:
// - key poses: every drawn bone (BodyModel::bones) of the subject, far to
//   near, with the depth of its midpoint and its side (BodyModel::joint_side);
//   the head disc and its nose tick (facing_direction, kNoseLengthFraction of
//   the radius long) where the subject has a head; ghost levels from the
//   latest pose (0) back;
// - trajectories: those of the snapshot's two joints that are the subject's,
//   over every frame of the range, simplified (Ramer–Douglas–Peucker) to
//   within kSceneToleranceFraction of the body height, each point keeping its
//   frame; an arrow where the path is at least kMinArrowPathFraction long;
// - travel: where its body centre goes from the first frame to the last.
// The floor line at the floor's height (BodyModel::floor_height) for views
// at most kGroundLineMaxElevationDegrees above the horizon. The picture's
// size: everything above (unsimplified) plus kSceneMarginFraction of the
// body height on every side. `body` is make_body_model(poses)
// (BodyAnalysis::body).
Scene2D make_scene(const Poses& poses, const BodyModel& body, const Snapshot& snapshot);

// The map make_scene takes a world point of the snapshot to its picture with,
// before rounding: picture = linear × world + offset (picture units, y down).
// A page that animates the figure in the snapshot's own view (the explorer,
// docs/explorer.md) projects every frame's joints with it.
struct PictureProjection {
  Eigen::Matrix<double, 2, 3> linear = Eigen::Matrix<double, 2, 3>::Zero();
  Eigen::Vector2d offset = Eigen::Vector2d::Zero();
};
PictureProjection picture_projection(const Poses& poses, const BodyModel& body,
                                     const Snapshot& snapshot);

// make_scene(...).aspect(), without building the picture: one pass over the
// frames instead of simplifying trajectories (the tree needs it for every node).
double scene_aspect(const Poses& poses, const BodyModel& body, const Snapshot& snapshot);

// Trajectory simplification tolerance: 0.2% of the body height, a fraction of
// a line width at any panel size (a panel is at least a body height tall).
inline constexpr double kSceneToleranceFraction = 0.002;
// Margin around the picture: 5% of the body height, so strokes and the head
// disc do not touch the panel frame.
inline constexpr double kSceneMarginFraction = 0.05;
// A trajectory shorter than this share of the body height shows no
// direction: it is drawn as a dot. About twice a trajectory line's width
// on a storyboard panel (1.5 pt lines; 40 mm panels show some 1.2 body heights).
inline constexpr double kMinArrowPathFraction = 0.03;
// The nose tick reaches this many head radii from the head's centre: half a
// radius beyond the disc, as MocapViz draws its figures' noses.
inline constexpr double kNoseLengthFraction = 1.5;
// Above this elevation the floor is seen as a plane, not as a line: no
// ground line (views from above show the path on the floor instead).
inline constexpr double kGroundLineMaxElevationDegrees = 30.0;

}  // namespace dyncomic
