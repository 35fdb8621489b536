#include "dyncomic/snapshot/view_selection.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

#include <Eigen/Geometry>

namespace dyncomic {
namespace {

// Scores this close (relative) are a tie, broken by the rules in the header;
// far below any difference the grid can make, far above rounding noise.
constexpr double kScoreTieTolerance = 1e-9;
// Directions whose score is within this share of the best are as good;
// choose_view picks among them by reading, facing and the cone axis. The views
// of neighbouring snapshots of one action (a figure waving on the spot) score
// within 0.1–1.5% of each other from the front and from behind; without the
// slack they flip between the two from panel to panel, and the tree sees a
// change of view between every pair (docs/method.md, "View").
constexpr double kViewScoreSlack = 0.02;
// A view sees the figures' fronts (backs) when its angle to their mean
// facing is below (above) 90° by more than this cosine, about 6°; views
// closer to square to the facing see them from beside.
constexpr double kFrontMinCosine = 0.1;
// Views within 90° of the cone axis: cos 90° = 0, less rounding.
constexpr double kConeSlack = 1e-9;
// Below this horizontal length a view counts as straight from above.
constexpr double kVerticalEpsilon = 1e-9;

struct Segments {
  std::vector<Eigen::Vector3d> steps;
  std::vector<double> squared;
};

Segments segments_of(const ViewContent& content) {
  Segments s;
  for (const auto& line : content.trajectories) {
    for (std::size_t k = 1; k < line.size(); ++k) {
      const Eigen::Vector3d step = line[k] - line[k - 1];
      s.steps.push_back(step);
      s.squared.push_back(step.squaredNorm());
    }
  }
  return s;
}

double projected_length(const Segments& segments, const Eigen::Vector3d& n) {
  double sum = 0;
  for (std::size_t k = 0; k < segments.steps.size(); ++k) {
    const double along = segments.steps[k].dot(n);
    sum += std::sqrt(std::max(segments.squared[k] - along * along, 0.0));
  }
  return sum;
}

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// Buffers of the hull, kept across the view search's ~1,300 directions and
// their figures so that the search allocates nothing per picture.
struct HullScratch {
  std::vector<Eigen::Vector2d> points, hull;
};

// convex_hull_area of scratch.points (which it sorts).
double hull_area_in_place(HullScratch& scratch) {
  std::vector<Eigen::Vector2d>& points = scratch.points;
  if (points.size() < 3) return 0;
  std::sort(points.begin(), points.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  std::vector<Eigen::Vector2d>& hull = scratch.hull;
  hull.resize(2 * points.size());
  std::size_t k = 0;
  for (const auto& p : points) {  // lower hull
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p) <= 0) --k;
    hull[k++] = p;
  }
  for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {  // upper hull
    while (k >= lower && cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  double twice = 0;
  for (std::size_t i = 0; i + 1 < k; ++i)
    twice += hull[i].x() * hull[i + 1].y() - hull[i + 1].x() * hull[i].y();
  return 0.5 * std::abs(twice);
}

// A basis of the picture plane of direction n; any orthonormal basis gives
// the same areas.
std::pair<Eigen::Vector3d, Eigen::Vector3d> picture_basis(const Eigen::Vector3d& n) {
  const Eigen::Vector3d helper =
      std::abs(n.y()) < 0.9 ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d e1 = helper.cross(n).normalized();
  return {e1, n.cross(e1)};
}

double projected_area(const ViewContent& content, const Eigen::Vector3d& n, HullScratch& scratch) {
  const auto [e1, e2] = picture_basis(n);
  double sum = 0;
  for (const auto& figure : content.figures) {
    scratch.points.clear();
    for (const auto& p : figure) scratch.points.emplace_back(p.dot(e1), p.dot(e2));
    sum += hull_area_in_place(scratch);
  }
  return sum;
}

// An upper bound of projected_area without a hull: per figure, the area of
// the octagon that bounds its projected points between their extremes
// along u, v, u + v and u - v. The hull lies inside it. Each corner the
// diagonals cut off is a right triangle whose legs t stay within the box
// side (the point at the box's extreme bounds them), and two triangles on
// one side never overlap, so the octagon's area is the box's less t^2 / 2
// per corner.
double projected_area_bound(const ViewContent& content, const Eigen::Vector3d& n) {
  const auto [e1, e2] = picture_basis(n);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  double sum = 0;
  for (const auto& figure : content.figures) {
    if (figure.size() < 3) continue;
    double u_min = kInf, u_max = -kInf, v_min = kInf, v_max = -kInf;
    double s_min = kInf, s_max = -kInf, d_min = kInf, d_max = -kInf;
    for (const auto& p : figure) {
      const double u = p.dot(e1), v = p.dot(e2);
      u_min = std::min(u_min, u), u_max = std::max(u_max, u);
      v_min = std::min(v_min, v), v_max = std::max(v_max, v);
      s_min = std::min(s_min, u + v), s_max = std::max(s_max, u + v);
      d_min = std::min(d_min, u - v), d_max = std::max(d_max, u - v);
    }
    const auto corner = [](double t) { return t > 0 ? 0.5 * t * t : 0.0; };
    sum += (u_max - u_min) * (v_max - v_min) - corner(s_min - (u_min + v_min)) -
           corner((u_max + v_max) - s_max) - corner((u_max - v_min) - d_max) -
           corner(d_min - (u_min - v_max));
  }
  return sum;
}

}  // namespace

std::vector<Eigen::Vector3d> view_grid() {
  std::vector<Eigen::Vector3d> grid;
  const int steps = static_cast<int>(std::lround(360.0 / kViewGridStepDegrees));
  const int rings = static_cast<int>(std::lround(90.0 / kViewGridStepDegrees));
  const double step = kViewGridStepDegrees * std::numbers::pi / 180.0;
  for (int ring = 0; ring < rings; ++ring) {
    const double latitude = ring * step;
    for (int k = 0; k < steps; ++k) {
      const double longitude = k * step;
      grid.emplace_back(std::cos(latitude) * std::sin(longitude), std::sin(latitude),
                        std::cos(latitude) * std::cos(longitude));
    }
  }
  grid.emplace_back(0.0, 1.0, 0.0);
  return grid;
}

double view_score(const ViewContent& content, const Eigen::Vector3d& direction,
                  double body_height) {
  HullScratch scratch;
  return projected_length(segments_of(content), direction) / body_height +
         projected_area(content, direction, scratch) / (body_height * body_height);
}

ViewChoice choose_view(const ViewContent& content, double body_height,
                       const std::optional<Eigen::Vector3d>& cone_axis,
                       const Eigen::Vector3d& top_view_up) {
  const Segments segments = segments_of(content);
  HullScratch scratch;
  const double area_unit = body_height * body_height;
  const auto score_of = [&](const Eigen::Vector3d& n, double length) {
    return length / body_height + projected_area(content, n, scratch) / area_unit;
  };
  // Where the duration travels, a direction and its counterpart on the other
  // side of the body are one line of sight: it scores the better of their two
  // scores, and its side is the one from which the travel reads left to right.
  const Eigen::Vector3d travel(content.travel.x(), 0.0, content.travel.z());
  const bool choose_side = travel.norm() >= kSideChoiceMinTravelFraction * body_height;

  struct Candidate {
    Eigen::Vector3d direction, up;
    double score, line, axis;
    int side;
    bool reads;
    // Before scoring: the lengths (exact) and the scores' upper bound.
    double length, counterpart_length, line_bound;
  };
  std::vector<Candidate> candidates;
  for (const Eigen::Vector3d& n : view_grid()) {
    const double axis = cone_axis ? n.dot(*cone_axis) : 0.0;
    if (cone_axis && axis < -kConeSlack) continue;
    const Eigen::Vector3d up = screen_up_for(n, top_view_up);
    const bool reads = content.travel.dot(up.cross(n)) > 0;  // travel along screen x
    // Which side of the figures it sees: +1 their fronts, -1 their backs, 0
    // from beside them (or facing unknown).
    const double facing = content.facing.norm();
    const double front = facing > 0 ? n.dot(content.facing) / facing : 0.0;
    const int side = front > kFrontMinCosine ? 1 : front < -kFrontMinCosine ? -1 : 0;
    const double length = projected_length(segments, n);
    double line_bound = length / body_height + projected_area_bound(content, n) / area_unit;
    double counterpart_length = 0;
    if (choose_side) {
      const Eigen::Vector3d counterpart(-n.x(), n.y(), -n.z());
      counterpart_length = projected_length(segments, counterpart);
      line_bound = std::max(line_bound, counterpart_length / body_height +
                                            projected_area_bound(content, counterpart) / area_unit);
    }
    const double unscored = -std::numeric_limits<double>::infinity();
    candidates.push_back(
        {n, up, unscored, unscored, axis, side, reads, length, counterpart_length, line_bound});
  }
  // Score the directions best bound first, and stop where no bound reaches
  // the slack window below the best score so far: the window only rises as
  // scores come in, so every direction left unscored lies below the final
  // window too, and the choice below is the one scoring every direction
  // makes (the hulls were most of the view search; on a long capture the
  // bounds spare most of them). The margin covers the rounding of a bound
  // against its hull's area.
  constexpr double kBoundMargin = 1e-9;
  std::vector<std::size_t> order(candidates.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return candidates[a].line_bound > candidates[b].line_bound;
  });
  double best_line = -std::numeric_limits<double>::infinity();
  for (const std::size_t i : order) {
    Candidate& c = candidates[i];
    const double window = best_line - kViewScoreSlack * std::abs(best_line);
    if (c.line_bound + kBoundMargin * std::abs(c.line_bound) < window) break;
    const Eigen::Vector3d& n = c.direction;
    c.score = score_of(n, c.length);
    c.line = choose_side
                 ? std::max(c.score, score_of({-n.x(), n.y(), -n.z()}, c.counterpart_length))
                 : c.score;
    best_line = std::max(best_line, c.line);
  }
  // Among the directions whose line of sight scores within kViewScoreSlack
  // of the best: the one from which the travel reads left to right (where
  // the duration travels), then one that sees the figures' fronts rather
  // than their backs, then the one nearest the cone axis, then grid order;
  // not the score, which among such near ties flips with the smallest
  // change of content. The whole motion's view is chosen so too (without
  // the axis), so within its own cone the root's snapshot, whose
  // candidates are a part of the whole motion's, finds it again.
  const double floor = best_line - kViewScoreSlack * std::abs(best_line);
  const Candidate* best = nullptr;
  for (const Candidate& c : candidates) {
    if (c.line < floor) continue;
    if (!best) {
      best = &c;
      continue;
    }
    int verdict = 0;
    if (choose_side && c.reads != best->reads) verdict = c.reads ? 1 : -1;
    if (verdict == 0 && c.side != best->side) verdict = c.side > best->side ? 1 : -1;
    if (verdict == 0 && std::abs(c.axis - best->axis) > kScoreTieTolerance)
      verdict = c.axis > best->axis ? 1 : -1;
    if (verdict > 0) best = &c;
  }
  if (!best) return {};
  return {best->direction, best->up, best->score};
}

Eigen::Vector3d dominant_travel(std::span<const Eigen::Vector3d> path) {
  if (path.empty()) return Eigen::Vector3d::Zero();
  const auto on_floor = [](const Eigen::Vector3d& v) { return Eigen::Vector3d(v.x(), 0.0, v.z()); };
  Eigen::Vector3d farthest = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : path) {
    const Eigen::Vector3d d = on_floor(p - path.front());
    if (d.squaredNorm() > farthest.squaredNorm()) farthest = d;
  }
  return farthest;
}

Eigen::Vector3d screen_up_for(const Eigen::Vector3d& direction,
                              const Eigen::Vector3d& top_view_up) {
  const Eigen::Vector3d world_up = Eigen::Vector3d::UnitY();
  Eigen::Vector3d up = world_up - world_up.dot(direction) * direction;
  if (up.norm() > kVerticalEpsilon) return up.normalized();
  up = top_view_up - top_view_up.dot(direction) * direction;
  if (up.norm() > kVerticalEpsilon) return up.normalized();
  // top_view_up along the view: any perpendicular will do.
  return direction.unitOrthogonal();
}

Eigen::Vector3d top_view_screen_up(const Eigen::Vector3d& entire_view,
                                   const Eigen::Vector3d& spread, const Eigen::Vector3d& travel) {
  const Eigen::Vector3d horizontal(entire_view.x(), 0.0, entire_view.z());
  if (horizontal.norm() > kVerticalEpsilon) return -horizontal.normalized();
  Eigen::Vector3d right(spread.x(), 0.0, spread.z());
  if (right.norm() <= kVerticalEpsilon) return {0.0, 0.0, -1.0};  // screen x = world x
  right.normalize();
  if (right.dot(travel) < 0) right = -right;
  // For a view along +y, right = up × y; so up = (right_z, 0, -right_x).
  return {right.z(), 0.0, -right.x()};
}

double convex_hull_area(std::span<const Eigen::Vector2d> input) {
  HullScratch scratch;
  scratch.points.assign(input.begin(), input.end());
  return hull_area_in_place(scratch);
}

}  // namespace dyncomic
