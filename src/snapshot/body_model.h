// Which joints of a skeleton make up the drawn body, and how much each counts.
//
// Skeletons differ wildly in how finely they subdivide a body (22 joints in
// bandai-1, 31 in CMU, 100 in Character Creator rigs with twist, face and
// finger bones) and some carry helper joints that are no body part (bandai's
// joint_Root, which stays at the origin). Speed (§5.1), trajectory choice
// (§4.1), pose distance (KGP02) and the view's key-pose area (§4.3) all work
// on the *body points* defined here, weighted so that the result does not
// depend on how many joints a rig happens to put along a limb.
#pragma once

#include <array>
#include <vector>

#include "dyncomic/motion/poses.h"
#include "dyncomic/snapshot/body_side.h"

namespace dyncomic {

// What one subject (one ROOT of the file) has of its own: the head its
// picture draws and the joints its facing is judged from.
struct SubjectBody {
  // The subject's head, a joint named so ("head", any case); -1 otherwise.
  int head = -1;
  // The joint the head disc sits on: the head's parent (neck), -1 if none.
  int head_base = -1;
  // Where each side's limbs attach to the trunk: body points on the left
  // (right) whose parent is on the centre line, outside the head (shoulders,
  // clavicles, hip joints). The line from the left ones to the right ones is
  // the body's left-right axis, so its facing (facing_direction). Empty
  // where the rig names no sides.
  std::vector<int> left_roots, right_roots;
};

struct BodyModel {
  // Joint indices (ascending) of the body points: every joint at one end of a
  // bone (Poses::is_bone), end sites included. Helper joints that touch no
  // bone (bandai's joint_Root) and degenerate end sites are left out.
  std::vector<int> points;
  // Per body point (same order), summing to 1: half the length of every bone
  // touching it, over the total bone length. The points then sample the stick
  // figure like a wire of uniform density, so a limb weighs by its length,
  // not by the number of joints a rig puts on it.
  std::vector<double> weights;
  // Drawn bones (parent joint, child joint): every bone except those inside
  // the head, which the head disc replaces (face rigs: jaw, eyes, teeth).
  std::vector<std::array<int, 2>> bones;
  // Per body point: the subject (ROOT) it belongs to; subjects numbered from 0.
  std::vector<int> point_subject;
  int subject_count = 1;
  // Per subject (subject_count entries): head and limb roots.
  std::vector<SubjectBody> subjects;
  // Per joint (every joint of the poses): the subject it belongs to, in the
  // numbering above (-1 for a joint on no bone), and its side: the side its
  // name gives (side_from_name), else its parent's, kCentre at the roots.
  std::vector<int> joint_subject;
  std::vector<BodySide> joint_side;

  double head_radius = 0;  // every subject's head disc, file units

  // Height (y) of the floor: a low percentile of the lowest body point per
  // frame, over evenly spaced frames of the whole motion (kFloorPercentile).
  double floor_height = 0;

  int point_count() const { return static_cast<int>(points.size()); }
};

// Head disc radius as a fraction of body height: a head is about one eighth of
// an adult's stature (the classic canon), so its radius is about 1/16.
inline constexpr double kHeadRadiusFraction = 1.0 / 16.0;

// The floor is the lowest body point of the 2% lowest frames: robust to a
// glitch frame, while any motion that touches the ground for a few percent
// of its frames finds it.
inline constexpr double kFloorPercentile = 0.02;

// The body model of a skeleton, measured on frame 0 (bones keep their length,
// that is what makes them bones); the floor over the whole motion. Throws
// RequestError for poses that are not normalised (require_normalized).
BodyModel make_body_model(const Poses& poses);

// Where the head disc of subject `subject` is in frame `f`, in world space:
// its head joint moved along the neck direction by one radius, so the disc
// sits on the neck rather than around it. Only meaningful when
// body.subjects[subject].head >= 0.
Eigen::Vector3d head_centre(const Poses& poses, const BodyModel& body, int subject, int f);

// The horizontal direction subject `subject` faces in frame `f` (unit, y = 0):
// world up × (right limb roots' centroid − left ones'), the forward of a
// body whose left and right the rig names. Zero where it names no sides or
// the trunk lies flat (its left-right axis vertical).
Eigen::Vector3d facing_direction(const Poses& poses, const BodyModel& body, int subject, int f);

}  // namespace dyncomic
