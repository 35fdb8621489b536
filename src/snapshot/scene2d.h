// The projected picture of one snapshot, independent of any drawing library.
// The renderer draws a Scene2D and nothing else; its JSON form (scene_json.h,
// docs/scene-format.md) is the same data, so a page that draws the JSON
// draws the same picture.
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "dyncomic/snapshot/body_side.h"

namespace dyncomic {

// Picture units: a thousandth of the motion's body height (kPictureUnitsPerBodyHeight),
// every coordinate a whole number of them. x to the right, y *down*, from
// the top-left corner of the picture, which spans [0, size.x] × [0, size.y];
// the renderer scales it uniformly into a panel.
inline constexpr double kPictureUnitsPerBodyHeight = 1000.0;

struct Scene2D {
  // One stick-figure bone of a key pose.
  struct Bone {
    Eigen::Vector2d from, to;
    // Distance of its midpoint along the view direction, towards the eye
    // (larger is nearer), picture units from the picture's centre plane.
    double depth = 0;
    BodySide side = BodySide::kCentre;
  };
  struct Head {
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();
    double radius = 0;
    // The facing cue: where a short nose tick from the centre ends (the
    // subject's facing, foreshortened by the view; at the centre when it
    // faces the eye or its facing is unknown).
    Eigen::Vector2d nose = Eigen::Vector2d::Zero();
  };
  // One subject's pose at a key frame (§4.2).
  struct KeyPose {
    int frame = 0;
    // 0 for the subject's latest key pose of the picture, 1 for the one
    // before it, …: older poses are drawn lighter (ghosts).
    int ghost = 0;
    std::vector<Bone> bones;   // far to near: the order to draw them in
    std::optional<Head> head;  // where the subject has a head
  };
  // A body point's path over the snapshot's frames (§4.1).
  struct Trajectory {
    int joint = 0;
    std::vector<Eigen::Vector2d> points;
    std::vector<int> frames;  // per point: the frame it was taken at (ascending)
    // Drawn as a line with an arrowhead where it ends; false for a path too
    // short to show a direction, drawn as a dot ("stays here").
    bool arrow = true;
  };
  struct Subject {
    std::vector<KeyPose> key_poses;        // in time order
    std::vector<Trajectory> trajectories;  // the subject's share of the two (§4.1)
    // Where the subject's body centre goes over the snapshot: last frame
    // minus first, picture units (y down).
    Eigen::Vector2d travel = Eigen::Vector2d::Zero();
  };

  std::vector<Subject> subjects;                   // in file order of their ROOTs
  std::optional<double> floor_y;                   // the floor's line, for views not from above
  Eigen::Vector2d size = Eigen::Vector2d::Zero();  // the picture's width and height

  // Natural width / height of the picture (the panel's width at height 1).
  double aspect() const;
};

}  // namespace dyncomic
