#include "dyncomic/snapshot/snapshot_builder.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "dyncomic/common/error.h"
#include "dyncomic/common/str_cat.h"
#include "dyncomic/motion/normalize.h"
#include "dyncomic/snapshot/frame_subsample.h"
#include "dyncomic/snapshot/key_pose_selection.h"
#include "dyncomic/snapshot/trajectory_selection.h"
#include "dyncomic/snapshot/view_selection.h"

namespace dyncomic {
namespace {

// The view search judges a trajectory by this many vertices, each the mean
// position over an equal share of the duration. A picture is read at the
// scale of its duration (§1: longer sequences show lower-resolution motion,
// the finer strokes are in the descendants' snapshots): 16 vertices trace the
// arc of a single stroke in detail, and the path of a long duration without
// the sway and bob of its single steps, which would otherwise add up over the
// steps and outweigh the key poses (a straight walk of a few seconds would be
// seen from above for its sideways sway). It also bounds the search's cost.
constexpr int kViewPathVertices = 16;
// Each vertex averages at most this many evenly spaced frames of its share.
constexpr int kViewPathFramesPerVertex = 16;
// The body centre's path, for the dominant travel, on at most this many
// evenly spaced frames: a vertex per sixteenth of a second of a 4-second
// duration, plenty to find the point farthest from the start.
constexpr int kTravelFrames = 64;

// The weighted centroid of the body points of `subject` (-1: of all subjects)
// in frame f.
Eigen::Vector3d body_centre(const Poses& poses, const BodyModel& body, int f, int subject = -1) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double total = 0;
  for (int k = 0; k < body.point_count(); ++k) {
    if (subject >= 0 && body.point_subject[k] != subject) continue;
    sum += body.weights[k] * poses.at(f, body.points[k]);
    total += body.weights[k];
  }
  return total > 0 ? Eigen::Vector3d(sum / total) : sum;
}

ViewContent view_content(const Poses& poses, const BodyModel& body, FrameRange range,
                         const std::array<int, 2>& joints, std::span<const int> key_frames) {
  ViewContent content;
  const int distinct = joints[0] == joints[1] ? 1 : 2;
  const int vertices = std::min(range.size(), kViewPathVertices);
  for (int t = 0; t < distinct; ++t) {
    std::vector<Eigen::Vector3d> line;
    line.reserve(static_cast<std::size_t>(vertices));
    for (int v = 0; v < vertices; ++v) {
      const FrameRange share{range.first + v * range.size() / vertices,
                             range.first + (v + 1) * range.size() / vertices - 1};
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      const std::vector<int> frames = evenly_spaced_frames(share, kViewPathFramesPerVertex);
      for (int f : frames) sum += poses.at(f, joints[t]);
      line.push_back(sum / static_cast<double>(frames.size()));
    }
    content.trajectories.push_back(std::move(line));
  }
  std::vector<Eigen::Vector3d> centre_path;
  for (int f : evenly_spaced_frames(range, kTravelFrames))
    centre_path.push_back(body_centre(poses, body, f));
  content.travel = dominant_travel(centre_path);
  for (int f : key_frames) {
    for (int subject = 0; subject < body.subject_count; ++subject) {
      content.facing += facing_direction(poses, body, subject, f);
      std::vector<Eigen::Vector3d> figure;
      for (int k = 0; k < body.point_count(); ++k)
        if (body.point_subject[k] == subject) figure.push_back(poses.at(f, body.points[k]));
      content.figures.push_back(std::move(figure));
    }
  }
  return content;
}

// Principal horizontal axis of the trajectory vertices (unit; zero if none).
Eigen::Vector3d horizontal_spread(const ViewContent& content) {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  int count = 0;
  for (const auto& line : content.trajectories)
    for (const auto& p : line) mean += Eigen::Vector2d(p.x(), p.z()), ++count;
  if (count < 2) return Eigen::Vector3d::Zero();
  mean /= count;
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  for (const auto& line : content.trajectories) {
    for (const auto& p : line) {
      const Eigen::Vector2d d = Eigen::Vector2d(p.x(), p.z()) - mean;
      scatter += d * d.transpose();
    }
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(scatter);
  const Eigen::Vector2d axis = solver.eigenvectors().col(1);
  return {axis.x(), 0.0, axis.y()};
}

struct ScreenBasis {
  Eigen::Vector3d right, up, toward_eye, centre;
  Eigen::Vector2d project(const Eigen::Vector3d& p) const {
    const Eigen::Vector3d d = p - centre;
    return {d.dot(right), d.dot(up)};
  }
  double depth(const Eigen::Vector3d& p) const { return (p - centre).dot(toward_eye); }
};

ScreenBasis screen_basis(const Snapshot& snapshot) {
  ScreenBasis basis;
  basis.toward_eye = snapshot.view_direction.normalized();
  Eigen::Vector3d up =
      snapshot.screen_up - snapshot.screen_up.dot(basis.toward_eye) * basis.toward_eye;
  basis.up = up.norm() > 1e-9 ? up.normalized()
                              : screen_up_for(basis.toward_eye, Eigen::Vector3d(0, 0, -1));
  basis.right = basis.up.cross(basis.toward_eye);
  basis.centre = Eigen::Vector3d::Zero();
  return basis;
}

// Ramer–Douglas–Peucker: indices of the vertices to keep (first and last
// always), so that no dropped vertex is farther than `tolerance` from the
// kept polyline.
std::vector<std::size_t> simplify(const std::vector<Eigen::Vector2d>& points, double tolerance) {
  const std::size_t n = points.size();
  if (n <= 2) {
    std::vector<std::size_t> all(n);
    for (std::size_t i = 0; i < n; ++i) all[i] = i;
    return all;
  }
  std::vector<std::uint8_t> keep(n, 0);
  keep[0] = keep[n - 1] = 1;
  std::vector<std::pair<std::size_t, std::size_t>> stack{{0, n - 1}};
  const double tolerance2 = tolerance * tolerance;
  while (!stack.empty()) {
    const auto [a, b] = stack.back();
    stack.pop_back();
    if (b <= a + 1) continue;
    const Eigen::Vector2d base = points[a], span = points[b] - points[a];
    const double span2 = span.squaredNorm();
    double worst = -1;
    std::size_t worst_index = a;
    for (std::size_t i = a + 1; i < b; ++i) {
      const Eigen::Vector2d d = points[i] - base;
      const double t = span2 > 0 ? std::clamp(d.dot(span) / span2, 0.0, 1.0) : 0.0;
      const double distance2 = (d - t * span).squaredNorm();
      if (distance2 > worst) worst = distance2, worst_index = i;
    }
    if (worst > tolerance2) {
      keep[worst_index] = 1;
      stack.emplace_back(a, worst_index);
      stack.emplace_back(worst_index, b);
    }
  }
  std::vector<std::size_t> kept;
  for (std::size_t i = 0; i < n; ++i)
    if (keep[i]) kept.push_back(i);
  return kept;
}

// The normalised-poses contract (require_normalized) and `range` inside them.
void require_range(const Poses& poses, FrameRange range) {
  require_normalized(poses);
  if (range.first < 0 || range.first > range.last || range.last >= poses.frame_count) {
    throw RequestError("range",
                       str_cat(std::to_string(range.first), ":", std::to_string(range.last)),
                       str_cat("the poses have frames 0:", std::to_string(poses.frame_count - 1)));
  }
}

struct Bounds {
  Eigen::Vector2d min{std::numeric_limits<double>::infinity(),
                      std::numeric_limits<double>::infinity()};
  Eigen::Vector2d max = -min;
  void add(const Eigen::Vector2d& p) {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
  void add(const Eigen::Vector2d& p, double radius) {
    add(p - Eigen::Vector2d::Constant(radius));
    add(p + Eigen::Vector2d::Constant(radius));
  }
};

}  // namespace

EntireView find_entire_view(const Poses& poses, const SnapshotContext& context) {
  require_normalized(poses);
  const BodyModel& body = context.body.body;
  const FrameRange all{0, poses.frame_count - 1};
  const std::array<int, 2> joints = select_trajectory_joints(poses, body, all);
  const std::vector<int> keys = select_key_frames(context.body.clouds, all, context.key_frame_pool);
  ViewContent content = view_content(poses, body, all, joints, keys);
  if (context.right_to_left) content.travel = -content.travel;
  const Eigen::Vector3d provisional_up(0.0, 0.0, -1.0);
  EntireView view;
  view.direction = choose_view(content, poses.body_height, std::nullopt, provisional_up).direction;
  view.top_view_up = top_view_screen_up(view.direction, horizontal_spread(content), content.travel);
  return view;
}

Snapshot make_snapshot(const Poses& poses, FrameRange range, const SnapshotContext& context) {
  require_range(poses, range);
  const BodyModel& body = context.body.body;
  Snapshot snapshot;
  snapshot.range = range;
  snapshot.trajectory_joints = select_trajectory_joints(poses, body, range);
  snapshot.key_frames = select_key_frames(context.body.clouds, range, context.key_frame_pool);
  ViewContent content =
      view_content(poses, body, range, snapshot.trajectory_joints, snapshot.key_frames);
  // Pages read right to left: travel should read that way too (the side of
  // the body seen is the other one, the picture the mirror image).
  if (context.right_to_left) content.travel = -content.travel;
  const ViewChoice choice =
      choose_view(content, poses.body_height, context.entire_view, context.top_view_up);
  snapshot.view_direction = choice.direction;
  snapshot.screen_up = choice.screen_up;
  return snapshot;
}

namespace {

// Where a snapshot's picture lies on the screen: its screen frame (centred on
// the selected components), the bounds of everything make_scene draws, and
// the map from the screen (poses' units, y up) to picture units. Both
// make_scene and scene_aspect use it, so a node's aspect is exactly that of
// its picture.
struct Framing {
  ScreenBasis basis;
  Bounds bounds;                   // screen coordinates, margin included
  std::optional<double> ground_y;  // screen y of the floor
  double scale = 1;                // picture units per poses' unit

  Eigen::Vector2d size() const {
    const Eigen::Vector2d extent = (bounds.max - bounds.min) * scale;
    return {std::ceil(extent.x()), std::ceil(extent.y())};
  }
  // A screen point in picture units: whole numbers, y down from the top-left.
  Eigen::Vector2d to_picture(const Eigen::Vector2d& screen) const {
    return {std::round((screen.x() - bounds.min.x()) * scale),
            std::round((bounds.max.y() - screen.y()) * scale)};
  }
  Eigen::Vector2d picture_of(const Eigen::Vector3d& world) const {
    return to_picture(basis.project(world));
  }
  double length(double poses_units) const { return std::round(poses_units * scale); }
};

// Where a subject's nose tick ends, on the screen: from the head's centre
// along its facing, kNoseLengthFraction of the radius, foreshortened by the view.
Eigen::Vector2d nose_tip(const Poses& poses, const BodyModel& body, const ScreenBasis& basis,
                         int subject, int f, const Eigen::Vector3d& head) {
  const Eigen::Vector3d forward = facing_direction(poses, body, subject, f);
  return basis.project(head + forward * (kNoseLengthFraction * body.head_radius));
}

Framing frame_scene(const Poses& poses, const BodyModel& body, const Snapshot& snapshot) {
  const FrameRange range = snapshot.range;
  Framing framing;
  ScreenBasis& basis = framing.basis;
  basis = screen_basis(snapshot);
  framing.scale = kPictureUnitsPerBodyHeight / poses.body_height;

  // Centre: middle of the 3D bounding box of the selected components.
  Eigen::Vector3d low = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d high = -low;
  for (int joint : snapshot.trajectory_joints) {
    for (int f = range.first; f <= range.last; ++f) {
      low = low.cwiseMin(poses.at(f, joint));
      high = high.cwiseMax(poses.at(f, joint));
    }
  }
  for (int f : snapshot.key_frames) {
    for (int j : body.points) {
      low = low.cwiseMin(poses.at(f, j));
      high = high.cwiseMax(poses.at(f, j));
    }
  }
  basis.centre = 0.5 * (low + high);

  Bounds& bounds = framing.bounds;
  for (int joint : snapshot.trajectory_joints)
    for (int f = range.first; f <= range.last; ++f) bounds.add(basis.project(poses.at(f, joint)));
  for (int f : snapshot.key_frames) {
    for (const auto& [parent, child] : body.bones) {
      bounds.add(basis.project(poses.at(f, parent)));
      bounds.add(basis.project(poses.at(f, child)));
    }
    for (int s = 0; s < body.subject_count; ++s) {
      if (body.subjects[s].head < 0) continue;
      const Eigen::Vector3d head = head_centre(poses, body, s, f);
      bounds.add(basis.project(head), body.head_radius);
      bounds.add(nose_tip(poses, body, basis, s, f, head));
    }
  }
  const double elevation =
      std::asin(std::clamp(basis.toward_eye.y(), -1.0, 1.0)) * 180.0 / std::numbers::pi;
  if (elevation <= kGroundLineMaxElevationDegrees) {
    framing.ground_y = (body.floor_height - basis.centre.y()) * basis.up.y();
    bounds.add(Eigen::Vector2d(bounds.min.x(), *framing.ground_y));
  }
  const double margin = kSceneMarginFraction * poses.body_height;
  bounds.min -= Eigen::Vector2d::Constant(margin);
  bounds.max += Eigen::Vector2d::Constant(margin);
  return framing;
}

double polyline_length(const std::vector<Eigen::Vector2d>& points) {
  double length = 0;
  for (std::size_t k = 1; k < points.size(); ++k) length += (points[k] - points[k - 1]).norm();
  return length;
}

}  // namespace

PictureProjection picture_projection(const Poses& poses, const BodyModel& body,
                                     const Snapshot& snapshot) {
  require_range(poses, snapshot.range);
  const Framing framing = frame_scene(poses, body, snapshot);
  const ScreenBasis& basis = framing.basis;
  // Framing::to_picture of ScreenBasis::project, written out: x = (p − c)·right
  // − min.x, y = max.y − (p − c)·up, both × scale.
  PictureProjection projection;
  projection.linear.row(0) = framing.scale * basis.right.transpose();
  projection.linear.row(1) = -framing.scale * basis.up.transpose();
  projection.offset = {-framing.scale * (basis.centre.dot(basis.right) + framing.bounds.min.x()),
                       framing.scale * (framing.bounds.max.y() + basis.centre.dot(basis.up))};
  return projection;
}

Scene2D make_scene(const Poses& poses, const BodyModel& body, const Snapshot& snapshot) {
  require_range(poses, snapshot.range);
  const FrameRange range = snapshot.range;
  const Framing framing = frame_scene(poses, body, snapshot);
  const ScreenBasis& basis = framing.basis;

  Scene2D scene;
  scene.size = framing.size();
  scene.subjects.resize(static_cast<std::size_t>(body.subject_count));
  const auto subject_of = [&](int joint) { return std::max(0, body.joint_subject[joint]); };

  for (int s = 0; s < body.subject_count; ++s) {
    Scene2D::Subject& subject = scene.subjects[s];
    const Eigen::Vector2d from = framing.picture_of(body_centre(poses, body, range.first, s));
    const Eigen::Vector2d to = framing.picture_of(body_centre(poses, body, range.last, s));
    subject.travel = to - from;
    const int keys = static_cast<int>(snapshot.key_frames.size());
    for (int k = 0; k < keys; ++k) {
      const int f = snapshot.key_frames[k];
      Scene2D::KeyPose pose;
      pose.frame = f;
      pose.ghost = keys - 1 - k;
      for (const auto& [parent, child] : body.bones) {
        if (subject_of(child) != s) continue;
        const Eigen::Vector3d& a = poses.at(f, parent);
        const Eigen::Vector3d& b = poses.at(f, child);
        pose.bones.push_back({framing.picture_of(a), framing.picture_of(b),
                              framing.length(basis.depth(0.5 * (a + b))), body.joint_side[child]});
      }
      // Far to near, so nearer limbs cross over farther ones; equal depths
      // keep the rig's order.
      std::stable_sort(
          pose.bones.begin(), pose.bones.end(),
          [](const Scene2D::Bone& x, const Scene2D::Bone& y) { return x.depth < y.depth; });
      if (body.subjects[s].head >= 0) {
        const Eigen::Vector3d head = head_centre(poses, body, s, f);
        Scene2D::Head disc;
        disc.centre = framing.picture_of(head);
        disc.radius = framing.length(body.head_radius);
        disc.nose = framing.to_picture(nose_tip(poses, body, basis, s, f, head));
        pose.head = disc;
      }
      subject.key_poses.push_back(std::move(pose));
    }
  }

  // The simplification tolerance in picture units; the points are rounded
  // after simplifying, which moves none by more than half a unit.
  const double tolerance = kSceneToleranceFraction * kPictureUnitsPerBodyHeight;
  const int distinct = snapshot.trajectory_joints[0] == snapshot.trajectory_joints[1] ? 1 : 2;
  for (int t = 0; t < distinct; ++t) {
    const int joint = snapshot.trajectory_joints[t];
    std::vector<Eigen::Vector2d> points;
    points.reserve(static_cast<std::size_t>(range.size()));
    for (int f = range.first; f <= range.last; ++f) {
      const Eigen::Vector2d q = basis.project(poses.at(f, joint));
      points.emplace_back((q.x() - framing.bounds.min.x()) * framing.scale,
                          (framing.bounds.max.y() - q.y()) * framing.scale);
    }
    Scene2D::Trajectory trajectory;
    trajectory.joint = joint;
    for (std::size_t i : simplify(points, tolerance)) {
      trajectory.points.push_back(points[i].array().round().matrix());
      trajectory.frames.push_back(range.first + static_cast<int>(i));
    }
    trajectory.arrow =
        polyline_length(trajectory.points) >= kMinArrowPathFraction * kPictureUnitsPerBodyHeight;
    scene.subjects[subject_of(joint)].trajectories.push_back(std::move(trajectory));
  }
  if (framing.ground_y) scene.floor_y = framing.to_picture({0.0, *framing.ground_y}).y();
  return scene;
}

double scene_aspect(const Poses& poses, const BodyModel& body, const Snapshot& snapshot) {
  require_range(poses, snapshot.range);
  Scene2D bounds_only;
  bounds_only.size = frame_scene(poses, body, snapshot).size();
  return bounds_only.aspect();
}

}  // namespace dyncomic
