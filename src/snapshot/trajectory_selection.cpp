#include "dyncomic/snapshot/trajectory_selection.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <numeric>

#include "dyncomic/snapshot/frame_subsample.h"

namespace dyncomic {
namespace {

// Lloyd iterations rarely exceed a handful on trajectories; this only bounds
// a pathological oscillation.
constexpr int kMaxIterations = 100;

using Trajectory = std::vector<Eigen::Vector3d>;  // one point per frame, centred

// Eq. 1 between two centred trajectories.
double tdist(const Trajectory& a, const Trajectory& b) {
  double sum = 0;
  for (std::size_t t = 0; t < a.size(); ++t) sum += (a[t] - b[t]).norm();
  return sum;
}

Trajectory weighted_mean(const std::vector<Trajectory>& trajectories, std::span<const int> members,
                         std::span<const double> weights) {
  Trajectory mean(trajectories.front().size(), Eigen::Vector3d::Zero());
  double total = 0;
  for (int m : members) total += weights[m];
  const bool uniform = total <= 0;
  if (uniform) total = static_cast<double>(members.size());
  for (int m : members) {
    const double w = (uniform ? 1.0 : weights[m]) / total;
    for (std::size_t t = 0; t < mean.size(); ++t) mean[t] += w * trajectories[m][t];
  }
  return mean;
}

// The trajectory farthest from `from` (the first of equals).
int farthest_from(const std::vector<Trajectory>& trajectories, const Trajectory& from) {
  int best = 0;
  double best_distance = -1;
  for (int i = 0; i < static_cast<int>(trajectories.size()); ++i) {
    const double d = tdist(trajectories[i], from);
    if (d > best_distance) best_distance = d, best = i;
  }
  return best;
}

// Each candidate's trajectory over `frames`, centred on its own mean (Eq. 1).
std::vector<Trajectory> centred_trajectories(const Poses& poses, std::span<const int> candidates,
                                             std::span<const int> frames) {
  std::vector<Trajectory> trajectories(candidates.size());
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    Trajectory& t = trajectories[i];
    t.reserve(frames.size());
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (int f : frames) {
      t.push_back(poses.at(f, candidates[i]));
      mean += t.back();
    }
    mean /= static_cast<double>(frames.size());
    for (auto& p : t) p -= mean;
  }
  return trajectories;
}

// The member of `members` nearest (Eq. 1) the weighted mean of `members`;
// the first of equals.
int nearest_to_mean(const std::vector<Trajectory>& trajectories, std::span<const int> members,
                    std::span<const double> weights) {
  const Trajectory mean = weighted_mean(trajectories, members, weights);
  int best_member = members.front();
  double best = -1;
  for (int i : members) {
    const double d = tdist(trajectories[i], mean);
    if (best < 0 || d < best) best = d, best_member = i;
  }
  return best_member;
}

// k-means with k = 2 over the trajectories of `subset` (indices into
// `trajectories`, at least two), as cluster_trajectories documents it;
// members are indices into `trajectories`.
std::array<std::vector<int>, 2> two_means(const std::vector<Trajectory>& trajectories,
                                          std::span<const int> subset,
                                          std::span<const double> weights) {
  std::vector<Trajectory> own;
  own.reserve(subset.size());
  std::vector<double> own_weights;
  for (int i : subset) {
    own.push_back(trajectories[i]);
    own_weights.push_back(weights[i]);
  }
  const int count = static_cast<int>(subset.size());
  std::vector<int> all(static_cast<std::size_t>(count));
  std::iota(all.begin(), all.end(), 0);
  std::array<Trajectory, 2> centres;
  centres[0] = own[farthest_from(own, weighted_mean(own, all, own_weights))];
  centres[1] = own[farthest_from(own, centres[0])];

  std::array<std::vector<int>, 2> members;
  std::vector<int> assignment(static_cast<std::size_t>(count), -1);
  for (int iteration = 0; iteration < kMaxIterations; ++iteration) {
    bool changed = false;
    for (int i = 0; i < count; ++i) {
      const int cluster = tdist(own[i], centres[1]) < tdist(own[i], centres[0]);
      if (cluster != assignment[i]) assignment[i] = cluster, changed = true;
    }
    for (auto& m : members) m.clear();
    for (int i = 0; i < count; ++i) members[assignment[i]].push_back(i);
    if (members[0].empty() || members[1].empty()) {
      // All trajectories alike (a rigid body translating): split off the one
      // farthest from the rest so that both clusters have a representative.
      const int c = members[0].empty() ? 0 : 1;
      auto& full = members[1 - c];
      const Trajectory mean = weighted_mean(own, full, own_weights);
      int odd = full.front();
      double farthest = -1;
      for (int i : full) {
        const double d = tdist(own[i], mean);
        if (d > farthest) farthest = d, odd = i;
      }
      full.erase(std::find(full.begin(), full.end(), odd));
      members[c].push_back(odd);
      break;
    }
    if (!changed && iteration > 0) break;
    for (int c = 0; c < 2; ++c) centres[c] = weighted_mean(own, members[c], own_weights);
  }
  for (auto& m : members)
    for (int& i : m) i = subset[i];
  return members;
}

// Path length of each trajectory (centring does not change it).
std::vector<double> path_lengths(const std::vector<Trajectory>& trajectories) {
  std::vector<double> lengths;
  lengths.reserve(trajectories.size());
  for (const Trajectory& t : trajectories) {
    double length = 0;
    for (std::size_t k = 1; k < t.size(); ++k) length += (t[k] - t[k - 1]).norm();
    lengths.push_back(length);
  }
  return lengths;
}

// Distances along the bones (frame 0's lengths; helper links, which are no
// bones, count 0) from `source` to every joint of its subject; infinite for
// the joints of other subjects.
std::vector<double> bone_distances_from(const Poses& poses, int source) {
  const int count = poses.joint_count();
  std::vector<std::vector<std::pair<int, double>>> links(static_cast<std::size_t>(count));
  for (int j = 0; j < count; ++j) {
    const int p = poses.parents[j];
    if (p < 0) continue;
    const bool bone = j < static_cast<int>(poses.is_bone.size()) && poses.is_bone[j] != 0;
    const double length = bone ? (poses.at(0, j) - poses.at(0, p)).norm() : 0.0;
    links[j].emplace_back(p, length);
    links[p].emplace_back(j, length);
  }
  std::vector<double> distance(static_cast<std::size_t>(count),
                               std::numeric_limits<double>::infinity());
  std::vector<int> stack{source};
  distance[source] = 0;
  while (!stack.empty()) {  // a tree: each joint is reached once
    const int j = stack.back();
    stack.pop_back();
    for (const auto& [k, length] : links[j]) {
      if (std::isfinite(distance[k])) continue;
      distance[k] = distance[j] + length;
      stack.push_back(k);
    }
  }
  return distance;
}

// Whether the joints `moving` hold two body parts: two joints of different
// subjects, or two at least `separation` apart along the bones. The largest
// distance within a set of a tree's nodes is found from the node farthest
// from any one of them.
bool spans_two_parts(const Poses& poses, std::span<const int> moving, double separation) {
  if (moving.size() < 2) return false;
  const auto farthest = [&](int from) {
    const std::vector<double> distance = bone_distances_from(poses, from);
    int best = from;
    for (int j : moving)
      if (distance[j] > distance[best]) best = j;
    return std::pair{best, distance[best]};
  };
  const auto [end, first_distance] = farthest(moving.front());
  if (!std::isfinite(first_distance)) return true;
  return farthest(end).second >= separation;
}

}  // namespace

TrajectoryClusters cluster_trajectories(const Poses& poses, std::span<const int> candidates,
                                        std::span<const double> weights,
                                        std::span<const int> frames) {
  assert(!candidates.empty() && weights.size() == candidates.size() && !frames.empty());
  const int count = static_cast<int>(candidates.size());
  TrajectoryClusters result;
  if (count == 1) {
    result.members[0] = {0};
    return result;
  }
  const std::vector<Trajectory> trajectories = centred_trajectories(poses, candidates, frames);
  std::vector<int> all(static_cast<std::size_t>(count));
  std::iota(all.begin(), all.end(), 0);
  result.members = two_means(trajectories, all, weights);
  for (int c = 0; c < 2; ++c)
    result.representatives[c] = nearest_to_mean(trajectories, result.members[c], weights);
  return result;
}

std::array<int, 2> select_trajectory_joints(const Poses& poses, const BodyModel& body,
                                            FrameRange range) {
  const std::vector<int> frames = evenly_spaced_frames(range, kTrajectoryClusterFrames);
  const int count = body.point_count();
  const auto joints_of = [&](int a, int b) {  // body point indices → ascending joints
    std::array<int, 2> joints{body.points[a], body.points[b]};
    std::sort(joints.begin(), joints.end());
    return joints;
  };
  if (count == 1) return joints_of(0, 0);

  const std::vector<Trajectory> trajectories = centred_trajectories(poses, body.points, frames);
  const std::span<const double> weights(body.weights);
  const auto representatives = [&](std::span<const int> subset) {
    const auto clusters = two_means(trajectories, subset, weights);
    return joints_of(nearest_to_mean(trajectories, clusters[0], weights),
                     nearest_to_mean(trajectories, clusters[1], weights));
  };
  std::vector<int> all(static_cast<std::size_t>(count));
  std::iota(all.begin(), all.end(), 0);
  const std::vector<double> paths = path_lengths(trajectories);
  const double most = *std::max_element(paths.begin(), paths.end());
  // A still duration: §4.1 as it stands.
  if (most < kStillPathFraction * poses.body_height) return representatives(all);

  std::vector<int> movers, mover_joints;
  for (int i = 0; i < count; ++i) {
    if (paths[i] < kMovingFraction * most) continue;
    movers.push_back(i);
    mover_joints.push_back(body.points[i]);
  }

  // Several subjects that move: one trajectory each for the two that move most.
  if (body.subject_count > 1) {
    std::vector<std::pair<double, int>> moving_subjects;  // (−motion, subject)
    for (int s = 0; s < body.subject_count; ++s) {
      double motion = 0;
      for (int i = 0; i < count; ++i)
        if (body.point_subject[i] == s) motion = std::max(motion, paths[i]);
      if (motion >= kSubjectMovingFraction * most) moving_subjects.emplace_back(-motion, s);
    }
    std::sort(moving_subjects.begin(), moving_subjects.end());
    if (moving_subjects.size() >= 2) {
      std::array<int, 2> chosen{};
      for (int k = 0; k < 2; ++k) {
        const int subject = moving_subjects[k].second;
        // The subject's own moving points, by its own most-moving one.
        const double own = -moving_subjects[k].first;
        std::vector<int> group;
        for (int i = 0; i < count; ++i)
          if (body.point_subject[i] == subject && paths[i] >= kMovingFraction * own)
            group.push_back(i);
        if (group.size() >= 2) {
          // The subject's group of its moving points that moves more.
          const auto clusters = two_means(trajectories, group, weights);
          const auto motion_of = [&](const std::vector<int>& members) {
            double sum = 0, total = 0;
            for (int i : members) sum += weights[i] * paths[i], total += weights[i];
            return total > 0 ? sum / total : 0.0;
          };
          group = motion_of(clusters[1]) > motion_of(clusters[0]) ? clusters[1] : clusters[0];
        }
        chosen[k] = nearest_to_mean(trajectories, group, weights);
      }
      return joints_of(chosen[0], chosen[1]);
    }
  }

  // Two body parts move: §4.1's two groups among the points that move.
  if (spans_two_parts(poses, mover_joints, kBodyPartSeparationFraction * poses.body_height))
    return representatives(movers);

  // One body part moves: its point nearest the movers' mean, and the point
  // of another body part (that far along the bones from the most-moving
  // point) that moves most, to say how much the rest moves.
  const int first = nearest_to_mean(trajectories, movers, weights);
  const int fastest =
      static_cast<int>(std::max_element(paths.begin(), paths.end()) - paths.begin());
  const std::vector<double> apart = bone_distances_from(poses, body.points[fastest]);
  int second = -1, fallback = -1;
  for (int i = 0; i < count; ++i) {
    if (i == first) continue;
    if (fallback < 0 || paths[i] > paths[fallback]) fallback = i;
    if (apart[body.points[i]] < kBodyPartSeparationFraction * poses.body_height) continue;
    if (second < 0 || paths[i] > paths[second]) second = i;
  }
  return joints_of(first, second >= 0 ? second : fallback);
}

}  // namespace dyncomic
