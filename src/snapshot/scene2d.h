// The projected picture of one snapshot, independent of any drawing library.
// The renderer only draws a Scene2D.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include <Eigen/Core>

namespace dyncomic {

// Scene coordinates: x to the right, y up (world up projected), in the poses'
// length units. The renderer scales the scene's bounds into a panel.
struct Scene2D {
  // A joint's path over the snapshot's frames (§4.1).
  struct Trajectory {
    int joint = 0;
    std::vector<Eigen::Vector2d> points;
    std::vector<double> frames;  // per vertex: the frame it was taken at (ascending)
  };
  // One stick-figure bone of a key pose.
  struct Bone {
    Eigen::Vector2d from, to;
    double depth = 0;  // distance along the view direction; larger is nearer the eye
  };
  // A key pose (§4.2) as stick figure.
  struct KeyPose {
    int frame = 0;
    std::vector<Bone> bones;
    std::optional<Eigen::Vector2d> head;  // centre of the head disc, where a head is known
    double head_radius = 0;
  };

  std::array<Trajectory, 2> trajectories;
  std::vector<KeyPose> key_poses;  // in time order
  std::optional<double> ground_y;  // floor line height, for views that are not from above
  Eigen::Vector2d min = Eigen::Vector2d::Zero();  // bounds of everything above, with a margin
  Eigen::Vector2d max = Eigen::Vector2d::Zero();

  // Natural width / height of the picture (the panel's width at height 1).
  double aspect() const;
};

}  // namespace dyncomic
