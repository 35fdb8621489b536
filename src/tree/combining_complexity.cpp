#include "dyncomic/tree/combining_complexity.h"

#include <algorithm>
#include <array>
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

// The nearest samples of one query frame: its kPoseRefineCandidates (or,
// where every frame is a sample, one) least squared distances, ascending,
// the earlier sample first on equal distances.
struct NearestSamples {
  std::array<double, kPoseRefineCandidates> squared{};
  std::array<int, kPoseRefineCandidates> index{};
  int count = 0;
};

// Adds sample j at squared distance d to `best`, which keeps `wanted` entries.
void keep_nearest(NearestSamples& best, int wanted, double d, int j) {
  const auto before = [&](int t) {
    return d < best.squared[t] || (d == best.squared[t] && j < best.index[t]);
  };
  if (best.count == wanted && !before(best.count - 1)) return;
  int t = best.count < wanted ? best.count++ : best.count - 1;
  for (; t > 0 && before(t - 1); --t) {
    best.squared[t] = best.squared[t - 1];
    best.index[t] = best.index[t - 1];
  }
  best.squared[t] = d;
  best.index[t] = j;
}

// The squared distances of squared_distances() one by one, bit for bit: each
// of A, B and C there is a sum of products that Eigen's matrix product
// (Eigen 3.4, SSE2 kernels of 2 doubles, 4 × 4 register blocks, the x86-64
// default) accumulates in the order of the summed index, one running sum per
// element, except for the rows of its one-packet panel (2 of the last 3
// columns of our row-major result, in every row of its 4-column panels),
// which sum the even and the odd terms of each 8-term stretch apart and add
// the two. With that kernel, the distances of only the pairs the search
// needs are computed, with the bits of the whole matrix; with any other, the
// whole matrix is.
using EigenTraits = Eigen::internal::gebp_traits<double, double>;
constexpr bool kElementwiseProduct = EIGEN_WORLD_VERSION == 3 && EIGEN_MAJOR_VERSION == 4 &&
                                     EigenTraits::LhsProgress == 2 && EigenTraits::mr == 4 &&
                                     EigenTraits::nr == 4
#ifdef EIGEN_VECTORIZE_FMA
                                     && false
#endif
    ;
// Below these sizes Eigen evaluates small products coefficient by coefficient
// (EIGEN_GEMM_TO_COEFFBASED_THRESHOLD, 20 for rows + columns + depth) or as
// matrix-vector products: the whole matrix is computed there.
constexpr int kElementwiseMinSize = 8;

// Σ term(k) for k < depth in the one-packet panel's order (see above).
template <class Term>
double paired_sum(int depth, const Term& term) {
  const int peeled = depth & ~7;
  double even = 0, odd = 0;
  for (int k = 0; k < peeled; k += 2) {
    even += term(k);
    odd += term(k + 1);
  }
  even += odd;
  for (int k = peeled; k < depth; ++k) even += term(k);
  return even;
}

double from_products(const PoseClouds& clouds, int query, int sample, double along, double across,
                     double vertical) {
  return std::max(
      clouds.norms[query] + clouds.norms[sample] - 2.0 * (std::hypot(along, across) + vertical),
      0.0);
}

// The squared distance of frames `query` and `sample` in the one-packet
// panel's order.
double paired_squared(const PoseClouds& clouds, int query, int sample) {
  const int p = clouds.point_count;
  const double *a = clouds.row(query), *b = clouds.row(sample);
  // [x | z] · [x | z], [x | z] · [z | −x] and y · y, as gather() lays them out.
  const double along = paired_sum(2 * p, [&](int k) { return a[k] * b[k]; });
  const double across =
      paired_sum(2 * p, [&](int k) { return k < p ? a[k] * b[p + k] : a[k] * -b[k - p]; });
  const double vertical = paired_sum(p, [&](int k) { return a[2 * p + k] * b[2 * p + k]; });
  return from_products(clouds, query, sample, along, across, vertical);
}

// The squared distances of frame `query` to `count` (≤ 4) sample frames in
// the order of one running sum per element; four at once so that the sums
// do not wait on each other.
void running_squared(const PoseClouds& clouds, int query, const int* samples, int count,
                     double* out) {
  const int p = clouds.point_count;
  const double* a = clouds.row(query);
  std::array<const double*, 4> b{};
  for (int l = 0; l < 4; ++l) b[l] = clouds.row(samples[std::min(l, count - 1)]);
  std::array<double, 4> along{}, across{}, vertical{};
  for (int k = 0; k < p; ++k)
    for (int l = 0; l < 4; ++l) {
      along[l] += a[k] * b[l][k];
      across[l] += a[k] * b[l][p + k];
    }
  for (int k = 0; k < p; ++k)
    for (int l = 0; l < 4; ++l) {
      along[l] += a[p + k] * b[l][p + k];
      across[l] += a[p + k] * -b[l][k];
    }
  for (int k = 0; k < p; ++k)
    for (int l = 0; l < 4; ++l) vertical[l] += a[2 * p + k] * b[l][2 * p + k];
  for (int l = 0; l < count; ++l)
    out[l] = from_products(clouds, query, samples[l], along[l], across[l], vertical[l]);
}

// Slack, in body heights, of the lower bounds of the search below: rounding
// makes a computed distance differ from the true one by at most about
// √(1e-13) ≈ 3e-7 body heights (the squared distance is a difference of sums
// of ~100 products of at most a few squared body heights, each rounded to
// 1e-16 of its size); every bound is lowered by 30 times that, so that a
// sample it leaves out is further from the query than the kept ones, as
// computed, by a wide margin. The bounds lose a thousandth of a pose
// distance unit per query; they only prune, the distances are exact.
constexpr double kBoundSlack = 1e-5;

// For every query frame its nearest samples (NearestSamples; `wanted` of
// them), the distances those of squared_distances(clouds, queries, samples)
// bit for bit. Queries are ascending frames of a duration, one frame or a
// few apart, so consecutive queries are near poses: by the triangle
// inequality of the aligned distance (a metric: the alignments are
// isometries), a query is at least d(sample, previous query) − d(previous
// query, query) from every sample. A sample whose bound lies beyond the
// wanted-th nearest distance found so far cannot be among the nearest and is
// not computed; its bound carries on to the next query. Most of a
// duration's samples are far from most of the other's frames, so most of
// the matrix is never computed.
std::vector<NearestSamples> nearest_samples_bounded(const PoseClouds& clouds,
                                                    std::span<const int> queries,
                                                    std::span<const int> samples, int wanted) {
  const int n = static_cast<int>(queries.size()), m = static_cast<int>(samples.size());
  // Eigen's panels (see kElementwiseProduct): its product of queries × samples
  // runs, transposed, over 4-sample panels, then 2-sample ones.
  const int full_rows = n / 4 * 4, full_columns = m / 4 * 4;
  const int paired_end = full_columns + (m - full_columns) / 2 * 2;
  const double infinity = std::numeric_limits<double>::infinity();
  std::vector<NearestSamples> result(queries.size());
  std::vector<double> bound(samples.size(), -infinity);  // lower bounds of the distance
  std::vector<int> done(samples.size(), -1);             // the query last computed against
  std::vector<int> running;
  running.reserve(samples.size());
  std::array<double, 4> four{};
  for (int i = 0; i < n; ++i) {
    NearestSamples& best = result[static_cast<std::size_t>(i)];
    const int query = queries[static_cast<std::size_t>(i)];
    const auto record = [&](int j, double squared) {
      done[j] = i;
      bound[j] = std::sqrt(squared);
      keep_nearest(best, wanted, squared, j);
    };
    const auto compute_one = [&](int j) {
      const int sample = samples[static_cast<std::size_t>(j)];
      if (i < full_rows && j >= full_columns && j < paired_end) {
        record(j, paired_squared(clouds, query, sample));
      } else {
        running_squared(clouds, query, &sample, 1, four.data());
        record(j, four[0]);
      }
    };
    double limit = infinity;
    if (i > 0) {
      const double step = std::sqrt(aligned_squared_distance(
                              clouds, queries[static_cast<std::size_t>(i - 1)], clouds, query)) +
                          kBoundSlack;
      for (double& b : bound) b -= step;
      // The previous query's nearest samples first: they set the limit.
      const NearestSamples& previous = result[static_cast<std::size_t>(i - 1)];
      for (int t = 0; t < previous.count; ++t) compute_one(previous.index[t]);
      if (best.count == wanted) limit = std::sqrt(best.squared[best.count - 1]) + kBoundSlack;
    }
    // In order, four at a time, the limit lowered as nearer samples turn up.
    running.clear();
    std::array<int, 4> frames{};
    const auto flush = [&] {
      const int count = static_cast<int>(running.size());
      for (int l = 0; l < count; ++l) frames[l] = samples[static_cast<std::size_t>(running[l])];
      running_squared(clouds, query, frames.data(), count, four.data());
      for (int l = 0; l < count; ++l) record(running[l], four[l]);
      running.clear();
      if (best.count == wanted) limit = std::sqrt(best.squared[best.count - 1]) + kBoundSlack;
    };
    for (int j = 0; j < m; ++j) {
      if (done[j] == i || bound[j] > limit) continue;
      if (i < full_rows && j >= full_columns && j < paired_end) {
        compute_one(j);
      } else {
        running.push_back(j);
        if (running.size() == 4) flush();
      }
    }
    if (!running.empty()) flush();
  }
  return result;
}

// The same from the whole matrix of squared_distances().
std::vector<NearestSamples> nearest_samples_from_matrix(const PoseClouds& clouds,
                                                        std::span<const int> queries,
                                                        std::span<const int> samples, int wanted) {
  const RowMatrix d = squared_distances(clouds, queries, samples);
  std::vector<NearestSamples> result(queries.size());
  for (Eigen::Index i = 0; i < d.rows(); ++i)
    for (Eigen::Index j = 0; j < d.cols(); ++j)
      keep_nearest(result[static_cast<std::size_t>(i)], wanted, d(i, j), static_cast<int>(j));
  return result;
}

// The nearest frame of `range` to `query`, from its nearest samples of
// `range` (ascending frames): a local search from each of them, over the
// frames between that sample's neighbours, with steps halving from a quarter
// of that span down to one frame. Poses change smoothly with time, so the
// distance to the query is smooth around its minima; several starts keep a
// long duration's other occurrences of a similar pose in the race.
// O(log spacing) distances each, where looking at every frame would cost
// O(spacing) and make the tree's cost grow with its depth.
double nearest_squared(const PoseClouds& clouds, int query, std::span<const int> samples,
                       FrameRange range, const NearestSamples& nearest) {
  const int count = static_cast<int>(samples.size());
  double best = nearest.squared[0];
  if (count == range.size()) return best;  // every frame is a sample
  for (int k = 0; k < nearest.count; ++k) {
    const int s = nearest.index[k];
    const int from = samples[static_cast<std::size_t>(std::max(s - 1, 0))];
    const int to = samples[static_cast<std::size_t>(std::min(s + 1, count - 1))];
    int at = samples[static_cast<std::size_t>(s)];
    double here = nearest.squared[k];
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
  // Where every frame of `to` is a sample only the nearest counts.
  const bool every_frame_sampled = static_cast<int>(samples.size()) == to.size();
  const int wanted =
      every_frame_sampled ? 1 : std::min(static_cast<int>(samples.size()), kPoseRefineCandidates);
  const bool elementwise = kElementwiseProduct && clouds.point_count >= kElementwiseMinSize &&
                           static_cast<int>(queries.size()) >= kElementwiseMinSize &&
                           static_cast<int>(samples.size()) >= kElementwiseMinSize;
  const std::vector<NearestSamples> best =
      elementwise ? nearest_samples_bounded(clouds, queries, samples, wanted)
                  : nearest_samples_from_matrix(clouds, queries, samples, wanted);
  std::vector<double> nearest(queries.size());
  for (std::size_t i = 0; i < queries.size(); ++i)
    nearest[i] = nearest_squared(clouds, queries[i], samples, to, best[i]);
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
