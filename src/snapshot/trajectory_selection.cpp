#include "dyncomic/snapshot/trajectory_selection.h"

#include <algorithm>
#include <cassert>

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

  // Each candidate's trajectory over the frames, centred on its own mean (Eq. 1).
  std::vector<Trajectory> trajectories(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) {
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

  std::vector<int> all(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) all[i] = i;
  std::array<Trajectory, 2> centres;
  centres[0] = trajectories[farthest_from(trajectories, weighted_mean(trajectories, all, weights))];
  centres[1] = trajectories[farthest_from(trajectories, centres[0])];

  std::vector<int> assignment(static_cast<std::size_t>(count), -1);
  for (int iteration = 0; iteration < kMaxIterations; ++iteration) {
    bool changed = false;
    for (int i = 0; i < count; ++i) {
      const int cluster = tdist(trajectories[i], centres[1]) < tdist(trajectories[i], centres[0]);
      if (cluster != assignment[i]) assignment[i] = cluster, changed = true;
    }
    for (auto& m : result.members) m.clear();
    for (int i = 0; i < count; ++i) result.members[assignment[i]].push_back(i);
    if (result.members[0].empty() || result.members[1].empty()) {
      // All trajectories alike (a rigid body translating): split off the one
      // farthest from the rest so that both clusters have a representative.
      const int c = result.members[0].empty() ? 0 : 1;
      auto& full = result.members[1 - c];
      const Trajectory mean = weighted_mean(trajectories, full, weights);
      int odd = full.front();
      double farthest = -1;
      for (int i : full) {
        const double d = tdist(trajectories[i], mean);
        if (d > farthest) farthest = d, odd = i;
      }
      full.erase(std::find(full.begin(), full.end(), odd));
      result.members[c].push_back(odd);
      break;
    }
    if (!changed && iteration > 0) break;
    for (int c = 0; c < 2; ++c)
      centres[c] = weighted_mean(trajectories, result.members[c], weights);
  }

  for (int c = 0; c < 2; ++c) {
    const Trajectory mean = weighted_mean(trajectories, result.members[c], weights);
    double best = -1;
    for (int i : result.members[c]) {
      const double d = tdist(trajectories[i], mean);
      if (best < 0 || d < best) best = d, result.representatives[c] = i;
    }
  }
  return result;
}

std::array<int, 2> select_trajectory_joints(const Poses& poses, const BodyModel& body,
                                            FrameRange range) {
  const std::vector<int> frames = evenly_spaced_frames(range, kTrajectoryClusterFrames);
  const TrajectoryClusters clusters =
      cluster_trajectories(poses, body.points, body.weights, frames);
  std::array<int, 2> joints{body.points[clusters.representatives[0]],
                            body.points[clusters.representatives[1]]};
  std::sort(joints.begin(), joints.end());
  return joints;
}

}  // namespace dyncomic
