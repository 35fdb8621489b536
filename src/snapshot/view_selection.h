// The view direction of a snapshot (§4.3, Eq. 2).
//
// The camera is orthographic, its up vector fixed to world up (+y), so only
// the direction n from the scene centre to the eye is free. Eq. 2 picks the
// n maximising len(n) + area(n): the projected length of the trajectory lines
// plus the projected area of the key poses. A length and an area only add in
// some unit; we take the body height as unit, so
//   score(n) = len(n) / h + area(n) / h²,
// with area(n) the sum over key poses (and subjects) of the area of the
// convex hull of their projected body points. This keeps the paper's raw sum
// — whose balance moves from the poses to the path as a duration gets
// longer: a step is seen from the side, a walk along a circle from above, as
// in the paper's figures — while making it independent of the file's unit.
// (Normalising each term by its maximum over the sampled directions, the
// other way to make them comparable, would weigh one pose as much as a
// ten-minute path and always choose the side view; docs/method.md.)
//
// Directions: a 10° latitude/longitude grid over the upper hemisphere. The
// lower one adds nothing: an orthographic picture along -n is the mirror image
// of the one along n, with the same lengths and areas, and a camera below the
// floor shows the figure through it. The whole motion's direction n*_entire
// is searched over all of them; every other snapshot only over those within
// 90° of it (§4.3), so the travel direction never flips between panels.
// Ties (n and -n on the horizon score alike) go to the direction in which the
// duration's travel reads left to right, then to the one nearer the cone
// axis, then to the grid order.
//
// The side (docs/method.md, "Left to right"): a direction n and its
// counterpart n' on the other side of the body (n turned 180° about the
// vertical) look along one line of sight from opposite sides: a path on the
// floor projects to the same length from both (its picture turned half
// round), poses to the same area on the horizon and to nearly the same
// above it. Where the duration travels (kSideChoiceMinTravelFraction), the
// search scores each direction with the better of its and its counterpart's
// scores and, of the two, takes the one from which the travel reads left to
// right, if the cone allows it. The whole motion's view is searched the
// same way, so the root's snapshot finds it again within its own cone.
#pragma once

#include <optional>
#include <span>
#include <vector>

#include <Eigen/Core>

namespace dyncomic {

// Grid step of latitude and longitude (§4.3: "a 10 degree angle step").
inline constexpr double kViewGridStepDegrees = 10.0;

// What the view is chosen for, in world space (y-up).
struct ViewContent {
  std::vector<std::vector<Eigen::Vector3d>> trajectories;  // polylines
  std::vector<std::vector<Eigen::Vector3d>> figures;  // point sets, one per key pose and subject
  // The duration's dominant travel (dominant_travel): what should read left
  // to right.
  Eigen::Vector3d travel = Eigen::Vector3d::Zero();
  // The sum of the figures' facing directions (facing_direction, one per
  // key pose and subject): the side their fronts are on.
  Eigen::Vector3d facing = Eigen::Vector3d::Zero();
};

// The side of a view is chosen for the travel only where the duration's
// dominant travel is at least this share of the body height: a step's half
// (a panel of one step travels 0.3–0.4 body heights), well above the drift
// of a figure on the spot (under 0.1).
inline constexpr double kSideChoiceMinTravelFraction = 0.25;

// Where a path goes, as one horizontal vector: from its first point to the
// one farthest from it (on the floor). A straight walk's is its net
// displacement; a walk there and back's is the way there; a circle's its
// diameter from the start. Zero for an empty path.
Eigen::Vector3d dominant_travel(std::span<const Eigen::Vector3d> path);

// The sampled directions: latitudes 0°, 10°, …, 80° × longitudes 0°, 10°, …,
// 350° (longitude 0 is +z, 90° is +x), then the pole +y. Unit vectors.
std::vector<Eigen::Vector3d> view_grid();

// The score of Eq. 2 as read above, in body-height units.
double view_score(const ViewContent& content, const Eigen::Vector3d& direction, double body_height);

// The best grid direction for `content`, the side chosen as the header
// says; with `cone_axis`, only directions within 90° of it are considered
// (n*_entire of §4.3). `score` is the direction's own score. `screen_up` of the result is
// screen_up_for(direction, top_view_up).
struct ViewChoice {
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d screen_up = Eigen::Vector3d::UnitY();
  double score = 0;
};
ViewChoice choose_view(const ViewContent& content, double body_height,
                       const std::optional<Eigen::Vector3d>& cone_axis,
                       const Eigen::Vector3d& top_view_up);

// The screen's up direction for a view (a unit vector perpendicular to it):
// world up projected into the picture plane, which is what "up vector fixed
// to world up" means; for a view from straight above, where that projection
// vanishes, `top_view_up` (horizontal, unit) instead. It is the limit of the
// projection as the camera climbs to the pole from the side opposite to
// top_view_up, so pictures from almost and from exactly straight above agree.
Eigen::Vector3d screen_up_for(const Eigen::Vector3d& direction, const Eigen::Vector3d& top_view_up);

// The screen-up of views from straight above for one motion: the limit of
// screen_up_for as the camera climbs from n*_entire to the pole, so a top
// view keeps the whole motion's left and right; when n*_entire is itself the
// pole, the up that lays the motion's main horizontal axis (`spread`, any
// horizontal vector, e.g. the principal axis of its path) along the screen's
// x, running with `travel` from left to right.
Eigen::Vector3d top_view_screen_up(const Eigen::Vector3d& entire_view,
                                   const Eigen::Vector3d& spread, const Eigen::Vector3d& travel);

// Area of the convex hull of 2D points (Andrew's monotone chain); 0 for fewer
// than three points or collinear ones.
double convex_hull_area(std::span<const Eigen::Vector2d> points);

}  // namespace dyncomic
