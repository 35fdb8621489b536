#include "dyncomic/tree/combining_complexity.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <numbers>
#include <span>
#include <vector>

#include <Eigen/Dense>

#include "dyncomic/snapshot/frame_subsample.h"

namespace dyncomic {
namespace {

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// Distance matrices are computed in blocks of this many rows and columns:
// three blocks of 256 × 512 doubles (3 MB) stay in the cache's reach and
// bound the memory of comparing durations of any length.
constexpr int kRowBlock = 256;
constexpr int kColumnBlock = 512;

// Rows of `frames` gathered as [x | z] (n × 2P), [z | −x] (n × 2P, the
// horizontal coordinates turned by 90°, for B of pose_distance.h) and y (n × P).
struct Gathered {
  RowMatrix horizontal, turned, vertical;
  std::vector<double> norms;
};

Gathered gather(const PoseClouds& clouds, std::span<const int> frames) {
  const int p = clouds.point_count;
  const auto n = static_cast<Eigen::Index>(frames.size());
  Gathered g;
  g.horizontal.resize(n, 2 * p);
  g.turned.resize(n, 2 * p);
  g.vertical.resize(n, p);
  g.norms.resize(frames.size());
  for (Eigen::Index i = 0; i < n; ++i) {
    const double* row = clouds.row(frames[static_cast<std::size_t>(i)]);
    for (int k = 0; k < p; ++k) {
      const double x = row[k], z = row[p + k];
      g.horizontal(i, k) = x;
      g.horizontal(i, p + k) = z;
      g.turned(i, k) = z;
      g.turned(i, p + k) = -x;
      g.vertical(i, k) = row[2 * p + k];
    }
    g.norms[static_cast<std::size_t>(i)] = clouds.norms[frames[static_cast<std::size_t>(i)]];
  }
  return g;
}

// Nearest squared aligned distances between two frame sets, both ways: for
// every row frame its nearest column frame, and for every column frame its
// nearest row frame (index into the other set; earliest on ties).
struct Nearest {
  std::vector<double> row_min, column_min;
  std::vector<int> row_arg, column_arg;
};

Nearest nearest_both_ways(const PoseClouds& clouds, std::span<const int> rows,
                          std::span<const int> columns) {
  const double infinity = std::numeric_limits<double>::infinity();
  Nearest result;
  result.row_min.assign(rows.size(), infinity);
  result.column_min.assign(columns.size(), infinity);
  result.row_arg.assign(rows.size(), 0);
  result.column_arg.assign(columns.size(), 0);
  const int row_count = static_cast<int>(rows.size());
  const int column_count = static_cast<int>(columns.size());
  for (int r0 = 0; r0 < row_count; r0 += kRowBlock) {
    const int rn = std::min(kRowBlock, row_count - r0);
    const Gathered a =
        gather(clouds, rows.subspan(static_cast<std::size_t>(r0), static_cast<std::size_t>(rn)));
    for (int c0 = 0; c0 < column_count; c0 += kColumnBlock) {
      const int cn = std::min(kColumnBlock, column_count - c0);
      const Gathered b = gather(
          clouds, columns.subspan(static_cast<std::size_t>(c0), static_cast<std::size_t>(cn)));
      // A, B and C of pose_distance.h for every pair, as three products.
      const RowMatrix along = a.horizontal * b.horizontal.transpose();
      const RowMatrix across = a.horizontal * b.turned.transpose();
      const RowMatrix vertical = a.vertical * b.vertical.transpose();
      for (int i = 0; i < rn; ++i) {
        for (int j = 0; j < cn; ++j) {
          const double squared =
              std::max(a.norms[i] + b.norms[j] -
                           2.0 * (std::hypot(along(i, j), across(i, j)) + vertical(i, j)),
                       0.0);
          if (squared < result.row_min[r0 + i])
            result.row_min[r0 + i] = squared, result.row_arg[r0 + i] = c0 + j;
          if (squared < result.column_min[c0 + j])
            result.column_min[c0 + j] = squared, result.column_arg[c0 + j] = r0 + i;
        }
      }
    }
  }
  return result;
}

std::vector<int> every_frame(FrameRange range) {
  std::vector<int> frames;
  for (int f = range.first; f <= range.last; ++f) frames.push_back(f);
  return frames;
}

double mean_distance(const std::vector<double>& squared) {
  double sum = 0;
  for (double s : squared) sum += pose_distance_from_squared(s);
  return squared.empty() ? 0.0 : sum / static_cast<double>(squared.size());
}

// Squared aligned distances between every row frame and every column frame
// (rows × columns), as three matrix products (A, B, C of pose_distance.h).
RowMatrix squared_distances(const PoseClouds& clouds, std::span<const int> rows,
                            std::span<const int> columns) {
  const Gathered a = gather(clouds, rows), b = gather(clouds, columns);
  const RowMatrix along = a.horizontal * b.horizontal.transpose();
  const RowMatrix across = a.horizontal * b.turned.transpose();
  RowMatrix d = a.vertical * b.vertical.transpose();
  for (Eigen::Index i = 0; i < d.rows(); ++i)
    for (Eigen::Index j = 0; j < d.cols(); ++j)
      d(i, j) =
          std::max(a.norms[static_cast<std::size_t>(i)] + b.norms[static_cast<std::size_t>(j)] -
                       2.0 * (std::hypot(along(i, j), across(i, j)) + d(i, j)),
                   0.0);
  return d;
}

// The nearest frame of `range` to `query`, from the squared distances to the
// samples of `range` (ascending frames): a local search from each of the
// kPoseRefineCandidates nearest samples, over the frames between that
// sample's neighbours, with steps halving from a quarter of that span down
// to one frame. Poses change smoothly with time, so the distance to the query
// is smooth around its minima; several starts keep a long duration's other
// occurrences of a similar pose in the race. O(log spacing) distances each,
// where looking at every frame would cost O(spacing) and make the tree's
// cost grow with its depth.
double nearest_squared(const PoseClouds& clouds, int query, std::span<const int> samples,
                       FrameRange range, const double* to_samples) {
  const int count = static_cast<int>(samples.size());
  const int starts = std::min(count, kPoseRefineCandidates);
  std::vector<int> order(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) order[i] = i;
  std::partial_sort(order.begin(), order.begin() + starts, order.end(), [&](int x, int y) {
    return to_samples[x] < to_samples[y] || (to_samples[x] == to_samples[y] && x < y);
  });
  double best = to_samples[order[0]];
  if (count == range.size()) return best;  // every frame is a sample
  for (int k = 0; k < starts; ++k) {
    const int s = order[k];
    const int from = samples[static_cast<std::size_t>(std::max(s - 1, 0))];
    const int to = samples[static_cast<std::size_t>(std::min(s + 1, count - 1))];
    int at = samples[static_cast<std::size_t>(s)];
    double here = to_samples[s];
    for (int step = std::max(1, (to - from) / 4); step >= 1; step /= 2) {
      for (bool moved = true; moved;) {
        moved = false;
        for (int g : {at - step, at + step}) {
          if (g < from || g > to) continue;
          const double d = aligned_squared_distance(clouds, query, clouds, g);
          if (d < here) here = d, at = g, moved = true;
        }
      }
    }
    best = std::min(best, here);
  }
  return best;
}

}  // namespace

double plane_term(const Eigen::Vector3d& view_a, const Eigen::Vector3d& view_b) {
  const double cosine = std::clamp(view_a.normalized().dot(view_b.normalized()), -1.0, 1.0);
  return std::min(std::acos(cosine) / (0.5 * std::numbers::pi), 1.0);
}

double length_term(FrameRange a, FrameRange b, double frame_time) {
  const double merged_seconds = (a.size() + b.size()) * frame_time;
  return std::log2(1.0 + merged_seconds / kLengthScale);
}

double pose_term(double pose_complexity) { return 1.0 - std::exp(-kPoseSigma * pose_complexity); }

double pose_complexity(const PoseClouds& clouds, FrameRange a, FrameRange b,
                       PoseComplexityMethod method) {
  assert(a.last < clouds.size() && b.last < clouds.size());
  if (method == PoseComplexityMethod::kExact) {
    // Both sums from one pass over every pair.
    const std::vector<int> rows = every_frame(a), columns = every_frame(b);
    const Nearest nearest = nearest_both_ways(clouds, rows, columns);
    return mean_distance(nearest.row_min) + mean_distance(nearest.column_min);
  }
  return directed_pose_complexity(clouds, a, b, method) +
         directed_pose_complexity(clouds, b, a, method);
}

double directed_pose_complexity(const PoseClouds& clouds, FrameRange from, FrameRange to,
                                PoseComplexityMethod method) {
  assert(from.last < clouds.size() && to.last < clouds.size());
  if (method == PoseComplexityMethod::kExact) {
    const std::vector<int> rows = every_frame(from), columns = every_frame(to);
    return mean_distance(nearest_both_ways(clouds, rows, columns).row_min);
  }
  // Sampled frames of `from`, each with its nearest frame of `to`.
  const std::vector<int> queries = evenly_spaced_frames(from, kPoseQueryFrames);
  const std::vector<int> samples = evenly_spaced_frames(to, kPoseReferenceFrames);
  const RowMatrix d = squared_distances(clouds, queries, samples);
  std::vector<double> nearest(queries.size());
  for (std::size_t i = 0; i < queries.size(); ++i)
    nearest[i] = nearest_squared(clouds, queries[i], samples, to,
                                 d.row(static_cast<Eigen::Index>(i)).data());
  return mean_distance(nearest);
}

CombiningComplexity combining_complexity(const Eigen::Vector3d& view_a, FrameRange a,
                                         const Eigen::Vector3d& view_b, FrameRange b,
                                         const PoseClouds& clouds, double frame_time,
                                         PoseComplexityMethod method) {
  return combine_terms(view_a, a, view_b, b, pose_complexity(clouds, a, b, method), frame_time);
}

CombiningComplexity combine_terms(const Eigen::Vector3d& view_a, FrameRange a,
                                  const Eigen::Vector3d& view_b, FrameRange b,
                                  double raw_pose_complexity, double frame_time) {
  CombiningComplexity c;
  c.plane = plane_term(view_a, view_b);
  c.raw_pose = raw_pose_complexity;
  c.pose = pose_term(c.raw_pose);
  c.length = length_term(a, b, frame_time);
  c.total = kPlaneWeight * c.plane + kPoseWeight * c.pose + kLengthWeight * c.length;
  return c;
}

}  // namespace dyncomic
