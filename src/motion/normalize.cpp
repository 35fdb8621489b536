#include "dyncomic/motion/normalize.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <string>

#include <Eigen/Eigenvalues>

#include "dyncomic/common/ascii.h"
#include "dyncomic/common/error.h"
#include "dyncomic/motion/frame_sampling.h"

namespace dyncomic {
namespace {

// The head–feet direction must be this consistent over the frames (length of
// the mean of its unit vectors) to be trusted; a body that lies or tumbles
// for most of the motion falls back to the geometric test.
constexpr double kMinHeadFeetAgreement = 0.3;
// Body height: this percentile (the median) of the per-frame vertical extent
// of the body. Standing, walking and most actions keep the body upright most
// of the time; the median ignores stretches with the arms raised above the
// head (a wave) as well as crouches and jumps. The top of the skull is not a
// joint in most skeletons, so this is a little below stature.
constexpr double kHeightPercentile = 0.5;

constexpr std::array<std::pair<UpAxis, std::string_view>, 6> kAxisNames{{
    {UpAxis::kPosX, "x"},
    {UpAxis::kNegX, "-x"},
    {UpAxis::kPosY, "y"},
    {UpAxis::kNegY, "-y"},
    {UpAxis::kPosZ, "z"},
    {UpAxis::kNegZ, "-z"},
}};

Eigen::Vector3d axis_vector(UpAxis axis) {
  switch (axis) {
    case UpAxis::kPosX:
      return Eigen::Vector3d::UnitX();
    case UpAxis::kNegX:
      return -Eigen::Vector3d::UnitX();
    case UpAxis::kPosY:
      return Eigen::Vector3d::UnitY();
    case UpAxis::kNegY:
      return -Eigen::Vector3d::UnitY();
    case UpAxis::kPosZ:
      return Eigen::Vector3d::UnitZ();
    case UpAxis::kNegZ:
      return -Eigen::Vector3d::UnitZ();
  }
  return Eigen::Vector3d::UnitY();
}

// The axis (±x, ±y, ±z) nearest to direction `d`.
UpAxis nearest_axis(const Eigen::Vector3d& d) {
  Eigen::Index i = 0;
  d.cwiseAbs().maxCoeff(&i);
  const bool positive = d[i] >= 0;
  switch (i) {
    case 0:
      return positive ? UpAxis::kPosX : UpAxis::kNegX;
    case 1:
      return positive ? UpAxis::kPosY : UpAxis::kNegY;
    default:
      return positive ? UpAxis::kPosZ : UpAxis::kNegZ;
  }
}

// The rotation taking `up` to +y: a proper rotation (det +1), so the
// handedness of the motion is kept.
Eigen::Matrix3d rotation_to_y_up(UpAxis up) {
  Eigen::Matrix3d r;
  switch (up) {
    case UpAxis::kPosY:
      r.setIdentity();
      break;
    case UpAxis::kNegY:
      r << 1, 0, 0, 0, -1, 0, 0, 0, -1;
      break;  // 180° about x
    case UpAxis::kPosZ:
      r << 1, 0, 0, 0, 0, 1, 0, -1, 0;
      break;  // (x, z, -y)
    case UpAxis::kNegZ:
      r << 1, 0, 0, 0, 0, -1, 0, 1, 0;
      break;  // (x, -z, y)
    case UpAxis::kPosX:
      r << 0, -1, 0, 1, 0, 0, 0, 0, 1;
      break;  // (-y, x, z)
    case UpAxis::kNegX:
      r << 0, 1, 0, -1, 0, 0, 0, 0, 1;
      break;  // (y, -x, z)
  }
  return r;
}

bool name_has_any(const std::string& name, std::initializer_list<std::string_view> parts) {
  return std::any_of(parts.begin(), parts.end(),
                     [&](std::string_view part) { return name.find(part) != std::string::npos; });
}

// Joints that are part of the drawn body: one end of a bone.
std::vector<std::uint8_t> body_joints(const Poses& poses) {
  std::vector<std::uint8_t> body(poses.joint_count(), 0);
  for (int j = 0; j < poses.joint_count(); ++j) {
    if (poses.is_bone[j]) {
      body[j] = 1;
      body[poses.parents[j]] = 1;
    }
  }
  return body;
}

// Head above feet: the mean unit vector from the feet to the head, where the
// skeleton names them (head; foot, toe, ankle, heel). Zero when unnamed.
Eigen::Vector3d head_feet_direction(const Poses& poses, const std::vector<int>& frames) {
  std::vector<int> heads, feet;
  for (int j = 0; j < poses.joint_count(); ++j) {
    const std::string name = ascii_lower(poses.joint_names[j]);
    if (name_has_any(name, {"head"})) heads.push_back(j);
    if (name_has_any(name, {"foot", "toe", "ankle", "heel"})) feet.push_back(j);
  }
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  if (heads.empty() || feet.empty()) return sum;
  for (int f : frames) {
    Eigen::Vector3d head = Eigen::Vector3d::Zero(), foot = Eigen::Vector3d::Zero();
    for (int j : heads) head += poses.at(f, j);
    for (int j : feet) foot += poses.at(f, j);
    const Eigen::Vector3d d =
        head / static_cast<double>(heads.size()) - foot / static_cast<double>(feet.size());
    if (d.norm() > 0) sum += d.normalized();
  }
  return frames.empty() ? sum : sum / static_cast<double>(frames.size());
}

// Without names: the body's long axis (principal axis of each frame's joint
// cloud, pooled over frames), pointing to the side where most joints lie
// above the body's centre (a human has more joints in the upper body: spine,
// neck, head, two arms with hands).
Eigen::Vector3d geometric_up_direction(const Poses& poses, const std::vector<int>& frames) {
  const std::vector<std::uint8_t> body = body_joints(poses);
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (int f : frames) {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    int count = 0;
    for (int j = 0; j < poses.joint_count(); ++j)
      if (body[j]) mean += poses.at(f, j), ++count;
    if (count == 0) continue;
    mean /= count;
    for (int j = 0; j < poses.joint_count(); ++j) {
      if (!body[j]) continue;
      const Eigen::Vector3d d = poses.at(f, j) - mean;
      scatter += d * d.transpose();
    }
  }
  // No body to judge (a lone joint): no direction; the caller keeps y.
  if (!(scatter.trace() > 0)) return Eigen::Vector3d::Zero();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(scatter);
  Eigen::Vector3d axis = solver.eigenvectors().col(2);  // largest eigenvalue
  long above = 0, below = 0;
  for (int f : frames) {
    std::vector<double> heights;
    for (int j = 0; j < poses.joint_count(); ++j)
      if (body[j]) heights.push_back(poses.at(f, j).dot(axis));
    if (heights.empty()) continue;
    const double lowest = *std::min_element(heights.begin(), heights.end());
    const double highest = *std::max_element(heights.begin(), heights.end());
    const double middle = 0.5 * (lowest + highest);
    for (double h : heights) (h > middle ? above : below) += 1;
  }
  return above >= below ? axis : Eigen::Vector3d(-axis);
}

LengthUnit guess_unit(double height) {
  // Adult-to-child statures (about 1.0–2.5 m) in each unit; CMU's unit is
  // 1/0.45 inch (5.64 cm), so a person is about 30 of them tall.
  if (height >= 0.8 && height < 2.6) return LengthUnit::kMetre;
  if (height >= 14 && height < 40) return LengthUnit::kCmuUnit;
  if (height >= 40 && height < 100) return LengthUnit::kInch;
  if (height >= 100 && height < 260) return LengthUnit::kCentimetre;
  if (height >= 800 && height < 2600) return LengthUnit::kMillimetre;
  return LengthUnit::kUnknown;
}

}  // namespace

UpAxis detect_up_axis(const Poses& file_space) {
  const std::vector<int> frames = sample_frames(file_space.frame_count, kAnalysisFrames);
  const Eigen::Vector3d named = head_feet_direction(file_space, frames);
  if (named.norm() >= kMinHeadFeetAgreement) return nearest_axis(named);
  const Eigen::Vector3d geometric = geometric_up_direction(file_space, frames);
  return geometric.allFinite() && geometric.norm() > 0 ? nearest_axis(geometric) : UpAxis::kPosY;
}

Poses normalize_poses(Poses poses, std::optional<UpAxis> up) {
  poses.file_up = up ? *up : detect_up_axis(poses);
  const Eigen::Matrix3d rotation = rotation_to_y_up(poses.file_up);
  if (!rotation.isIdentity())
    for (Eigen::Vector3d& p : poses.positions) p = rotation * p;
  poses.y_up = true;

  const std::vector<int> frames = sample_frames(poses.frame_count, kAnalysisFrames);
  const std::vector<std::uint8_t> body = body_joints(poses);
  std::vector<double> extents;
  for (int f : frames) {
    double lowest = std::numeric_limits<double>::infinity(), highest = -lowest;
    for (int j = 0; j < poses.joint_count(); ++j) {
      if (!body[j]) continue;
      lowest = std::min(lowest, poses.at(f, j).y());
      highest = std::max(highest, poses.at(f, j).y());
    }
    if (highest >= lowest) extents.push_back(highest - lowest);
  }
  if (!extents.empty()) {
    const auto k =
        static_cast<std::size_t>(kHeightPercentile * static_cast<double>(extents.size() - 1));
    std::nth_element(extents.begin(), extents.begin() + static_cast<std::ptrdiff_t>(k),
                     extents.end());
    poses.body_height = extents[k];
  }
  poses.unit_guess = guess_unit(poses.body_height);
  // Every later threshold is relative to the body height, so it must be
  // positive: a skeleton with no vertical extent (one joint, no bones, a
  // body lying flat throughout) takes the largest side of the box around
  // all its joints, or 1 file unit when they all sit on one point.
  if (!(poses.body_height > 0)) {
    Eigen::Vector3d low = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector3d high = -low;
    for (const Eigen::Vector3d& p : poses.positions) low = low.cwiseMin(p), high = high.cwiseMax(p);
    const double extent = poses.positions.empty() ? 0.0 : (high - low).maxCoeff();
    poses.body_height = extent > 0 && std::isfinite(extent) ? extent : 1.0;
  }
  return poses;
}

void require_normalized(const Poses& poses) {
  const char* problem = nullptr;
  if (!poses.y_up) {
    problem =
        "are in the file's own axes; normalise them first (normalize_poses, or load_motion "
        "with PoseSpace::kNormalized)";
  } else if (!(poses.body_height > 0) || !std::isfinite(poses.body_height)) {
    problem = "have no positive body height; normalise them first (normalize_poses)";
  } else if (!(poses.frame_time > 0) || !std::isfinite(poses.frame_time)) {
    problem = "have no positive frame time";
  } else if (poses.frame_count < 1 || poses.joint_count() < 1) {
    problem = "hold no frame or no joint";
  } else if (poses.positions.size() != static_cast<std::size_t>(poses.frame_count) *
                                           static_cast<std::size_t>(poses.joint_count()) ||
             poses.parents.size() != poses.joint_names.size()) {
    problem = "do not hold one position per joint and frame";
  }
  if (problem != nullptr) throw RequestError("poses", poses.source, problem);
}

std::string_view to_string(UpAxis axis) {
  for (const auto& [value, name] : kAxisNames)
    if (value == axis) return name;
  return "y";
}

std::optional<UpAxis> parse_up_axis(std::string_view text) {
  std::string name = ascii_lower(text);
  if (!name.empty() && name.front() == '+') name.erase(0, 1);
  for (const auto& [value, axis_name] : kAxisNames)
    if (name == axis_name) return value;
  return std::nullopt;
}

std::string_view to_string(LengthUnit unit) {
  switch (unit) {
    case LengthUnit::kMetre:
      return "m";
    case LengthUnit::kCentimetre:
      return "cm";
    case LengthUnit::kMillimetre:
      return "mm";
    case LengthUnit::kInch:
      return "inch";
    case LengthUnit::kCmuUnit:
      return "CMU unit (1/0.45 inch)";
    case LengthUnit::kUnknown:
      break;
  }
  return "unknown";
}

Eigen::Vector3d up_vector(UpAxis axis) { return axis_vector(axis); }

}  // namespace dyncomic
