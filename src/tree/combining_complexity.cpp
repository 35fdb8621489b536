#include "tree/combining_complexity.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <numbers>
#include <span>
#include <vector>

#include <Eigen/Dense>

#include "snapshot/frame_subsample.h"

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
    const Gathered a = gather(clouds, rows.subspan(static_cast<std::size_t>(r0),
                                                   static_cast<std::size_t>(rn)));
    for (int c0 = 0; c0 < column_count; c0 += kColumnBlock) {
      const int cn = std::min(kColumnBlock, column_count - c0);
      const Gathered b = gather(clouds, columns.subspan(static_cast<std::size_t>(c0),
                                                        static_cast<std::size_t>(cn)));
      // A, B and C of pose_distance.h for every pair, as three products.
      const RowMatrix along = a.horizontal * b.horizontal.transpose();
      const RowMatrix across = a.horizontal * b.turned.transpose();
      const RowMatrix vertical = a.vertical * b.vertical.transpose();
      for (int i = 0; i < rn; ++i) {
        for (int j = 0; j < cn; ++j) {
          const double squared = std::max(
              a.norms[i] + b.norms[j] -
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

// Refines nearest squared distances found among `samples` of `range`: from
// each query's best sample, a pattern search over the frames between that
// sample's neighbours, with steps halving from half the sample spacing down
// to one frame (poses change smoothly with time, so the distance to the
// query is smooth around its minimum). O(log spacing) distances per query,
// where looking at every frame between the neighbours would cost O(spacing)
// and make the tree's cost grow with its depth.
void refine(const PoseClouds& clouds, std::span<const int> queries, std::span<const int> samples,
            FrameRange range, std::vector<double>& best, const std::vector<int>& best_sample) {
  if (static_cast<int>(samples.size()) == range.size()) return;  // all frames seen already
  const int last = static_cast<int>(samples.size()) - 1;
  for (std::size_t q = 0; q < queries.size(); ++q) {
    const int s = best_sample[q];
    const int from = samples[static_cast<std::size_t>(std::max(s - 1, 0))];
    const int to = samples[static_cast<std::size_t>(std::min(s + 1, last))];
    int at = samples[static_cast<std::size_t>(s)];
    for (int step = std::max(1, (to - from) / 4); step >= 1; step /= 2) {
      bool moved = true;
      while (moved) {
        moved = false;
        for (int g : {at - step, at + step}) {
          if (g < from || g > to) continue;
          const double d = aligned_squared_distance(clouds, queries[q], clouds, g);
          if (d < best[q]) best[q] = d, at = g, moved = true;
        }
      }
    }
  }
}

}  // namespace

double plane_term(const Eigen::Vector3d& view_a, const Eigen::Vector3d& view_b) {
  const double cosine = std::clamp(view_a.normalized().dot(view_b.normalized()), -1.0, 1.0);
  return std::min(std::acos(cosine) / (0.5 * std::numbers::pi), 1.0);
}

double length_term(FrameRange a, FrameRange b, double frame_time) {
  const double difference = std::abs(a.size() - b.size()) * frame_time;
  return 1.0 - std::exp(-kLengthSigma * difference);
}

double pose_term(double pose_complexity) { return 1.0 - std::exp(-kPoseSigma * pose_complexity); }

double pose_complexity(const PoseClouds& clouds, FrameRange a, FrameRange b,
                       PoseComplexityMethod method) {
  assert(a.last < clouds.size() && b.last < clouds.size());
  if (method == PoseComplexityMethod::kExact) {
    const std::vector<int> rows = every_frame(a), columns = every_frame(b);
    const Nearest nearest = nearest_both_ways(clouds, rows, columns);
    return mean_distance(nearest.row_min) + mean_distance(nearest.column_min);
  }
  static_assert(kPoseQueryFrames == kPoseReferenceFrames,
                "one sample set serves as queries and as references");
  const std::vector<int> rows = evenly_spaced_frames(a, kPoseQueryFrames);
  const std::vector<int> columns = evenly_spaced_frames(b, kPoseQueryFrames);
  Nearest nearest = nearest_both_ways(clouds, rows, columns);
  refine(clouds, rows, columns, b, nearest.row_min, nearest.row_arg);
  refine(clouds, columns, rows, a, nearest.column_min, nearest.column_arg);
  return mean_distance(nearest.row_min) + mean_distance(nearest.column_min);
}

CombiningComplexity combining_complexity(const Eigen::Vector3d& view_a, FrameRange a,
                                         const Eigen::Vector3d& view_b, FrameRange b,
                                         const PoseClouds& clouds, double frame_time,
                                         PoseComplexityMethod method) {
  CombiningComplexity c;
  c.plane = plane_term(view_a, view_b);
  c.raw_pose = pose_complexity(clouds, a, b, method);
  c.pose = pose_term(c.raw_pose);
  c.length = length_term(a, b, frame_time);
  c.total = kPlaneWeight * c.plane + kPoseWeight * c.pose + kLengthWeight * c.length;
  return c;
}

}  // namespace dyncomic
