#include "dyncomic/tree/combining_complexity.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "dyncomic/snapshot/body_model.h"
#include "dyncomic/snapshot/frame_subsample.h"

#include "snapshot/test_poses.h"
#include "support/shared_data.h"

namespace dyncomic {
namespace {

Eigen::Vector3d at_angle(double degrees) {
  const double a = degrees * std::numbers::pi / 180;
  return {std::sin(a), 0.0, std::cos(a)};
}

TEST(CombiningComplexity, PlaneTermIsTheAngleOverNinetyDegreesCappedAtOne) {
  const Eigen::Vector3d n = at_angle(0);
  EXPECT_NEAR(plane_term(n, at_angle(0)), 0.0, 1e-7);
  EXPECT_NEAR(plane_term(n, at_angle(45)), 0.5, 1e-12);
  EXPECT_NEAR(plane_term(n, at_angle(90)), 1.0, 1e-12);
  EXPECT_NEAR(plane_term(n, at_angle(135)), 1.0, 1e-12);
  EXPECT_NEAR(plane_term(n, at_angle(180)), 1.0, 1e-12);
  EXPECT_NEAR(plane_term(n, Eigen::Vector3d(0, 1, 1).normalized()), 0.5, 1e-12);
}

TEST(CombiningComplexity, LengthTermCountsDoublingsOfTheMergedDurationInSeconds) {
  // log2(1 + (‖a‖ + ‖b‖) / τ), τ = 5 s: 1 at τ, one more for every doubling
  // beyond, whatever the frame rate.
  EXPECT_NEAR(length_term({0, 119}, {120, 299}, 1.0 / 60), 1.0, 1e-12);   // 2 s + 3 s
  EXPECT_NEAR(length_term({0, 239}, {240, 599}, 1.0 / 120), 1.0, 1e-12);  // the same at 120 fps
  EXPECT_NEAR(length_term({0, 299}, {300, 1199}, 1.0 / 80), 2.0, 1e-12);  // 15 s
  EXPECT_NEAR(length_term({0, 0}, {1, 1}, 1.0 / 30), std::log2(1 + 2.0 / 30 / 5), 1e-12);
  // Only the sum counts (the shorter pair combines first, §5.2), and it has no
  // ceiling: ten minutes and an hour are told apart as well as 5 s and 10 s.
  EXPECT_EQ(length_term({0, 9}, {10, 99}, 0.01), length_term({0, 49}, {50, 99}, 0.01));
  const double ten_minutes = length_term({0, 35999}, {36000, 71999}, 1.0 / 120);
  const double one_hour = length_term({0, 215999}, {216000, 431999}, 1.0 / 120);
  EXPECT_NEAR(one_hour - ten_minutes, std::log2((1 + 3600.0 / 5) / (1 + 600.0 / 5)), 1e-12);
  EXPECT_GT(one_hour - ten_minutes, 2.5);
}

TEST(CombiningComplexity, PoseTermFollowsEquationSeven) {
  EXPECT_EQ(pose_term(0), 0.0);
  EXPECT_NEAR(pose_term(100), 1 - std::exp(-3.0), 1e-12);  // σ1 = 0.03
  EXPECT_LT(pose_term(10), pose_term(20));
}

TEST(CombiningComplexity, WeightsOfEquationNine) {
  Poses poses = testing::blank_poses(testing::figure_names(), testing::figure_parents(), 90);
  for (int f = 0; f < 90; ++f)
    testing::set_figure(poses, f, Eigen::Vector3d(0, 0.95, 0.01 * f), f < 30 ? 0.3 : 1.1, 0.01 * f);
  const BodyModel body = make_body_model(poses);
  const PoseClouds clouds = make_pose_clouds(poses, body);
  const CombiningComplexity c =
      combining_complexity(at_angle(0), {0, 29}, at_angle(30), {30, 89}, clouds, poses.frame_time);
  EXPECT_NEAR(c.plane, 1.0 / 3, 1e-12);
  EXPECT_NEAR(c.length, std::log2(1 + 1.5 / 5), 1e-12);  // 90 frames at 60 fps
  EXPECT_NEAR(c.pose, pose_term(c.raw_pose), 1e-15);
  EXPECT_GT(c.raw_pose, 0.0);
  EXPECT_NEAR(c.total, 0.5 * c.plane + 1.0 * c.pose + 1.5 * c.length, 1e-15);
}

// A slow but obviously correct Eq. 4.
double brute_force_one_way(const Poses& poses, const BodyModel& body, FrameRange from,
                           FrameRange to) {
  double sum = 0;
  for (int f = from.first; f <= from.last; ++f) {
    double nearest = 1e300;
    for (int g = to.first; g <= to.last; ++g)
      nearest = std::min(nearest, pose_distance(poses, body, f, g));
    sum += nearest;
  }
  return sum / from.size();
}

double brute_force_pose_complexity(const Poses& poses, const BodyModel& body, FrameRange a,
                                   FrameRange b) {
  return brute_force_one_way(poses, body, a, b) + brute_force_one_way(poses, body, b, a);
}

TEST(PoseComplexity, ExactIsEquationFourAndSampledIsExactOnShortDurations) {
  DYNCOMIC_REQUIRE_SHARED_DATA();
  const Poses poses = testing::load_poses(::dyncomic::testing::shared_data_dir() /
                                          "bandai-1/data/dataset-1_kick_normal_001.bvh");
  const BodyModel body = make_body_model(poses);
  const PoseClouds clouds = make_pose_clouds(poses, body);
  for (auto [a, b] : {std::pair<FrameRange, FrameRange>{{0, 33}, {34, 101}},
                      {{100, 160}, {161, 200}},
                      {{10, 10}, {11, 90}}}) {
    SCOPED_TRACE(a.first);
    const double expected = brute_force_pose_complexity(poses, body, a, b);
    EXPECT_NEAR(pose_complexity(clouds, a, b, PoseComplexityMethod::kExact), expected,
                1e-9 * expected);
    EXPECT_NEAR(pose_complexity(clouds, a, b, PoseComplexityMethod::kSampled), expected,
                1e-9 * expected);
    // Eq. 4's two sums one at a time.
    const double one_way = brute_force_one_way(poses, body, a, b);
    for (auto method : {PoseComplexityMethod::kExact, PoseComplexityMethod::kSampled})
      EXPECT_NEAR(directed_pose_complexity(clouds, a, b, method), one_way, 1e-9 * one_way);
  }
  // A duration against itself: every frame finds itself.
  EXPECT_NEAR(pose_complexity(clouds, {0, 99}, {0, 99}, PoseComplexityMethod::kExact), 0.0, 1e-4);
}

TEST(PoseComplexity, SampledStaysWithinTwoPercentOnLongDurations) {
  DYNCOMIC_REQUIRE_SHARED_DATA();
  // Durations of several hundred frames at 120 fps (well over kPoseQueryFrames).
  const Poses poses =
      testing::load_poses(::dyncomic::testing::shared_data_dir() / "cmu-131/131_03.bvh");
  const BodyModel body = make_body_model(poses);
  const PoseClouds clouds = make_pose_clouds(poses, body);
  for (auto [a, b] : {std::pair<FrameRange, FrameRange>{{0, 499}, {500, 1101}},
                      {{200, 459}, {460, 899}},
                      {{0, 150}, {151, 1000}}}) {
    SCOPED_TRACE(a.first);
    const double exact = pose_complexity(clouds, a, b, PoseComplexityMethod::kExact);
    const double sampled = pose_complexity(clouds, a, b, PoseComplexityMethod::kSampled);
    EXPECT_NEAR(sampled, exact, 0.02 * exact);
  }
}

// The sampled C_pose as it was first written, for the test below: the whole
// matrix of squared distances of the query frames to the sampled frames as
// three Eigen products, then a partial sort of each row for the starts of
// the local search.
using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

RowMatrix whole_matrix(const PoseClouds& clouds, const std::vector<int>& rows,
                       const std::vector<int>& columns) {
  const int p = clouds.point_count;
  const auto gathered = [&](const std::vector<int>& frames, RowMatrix& horizontal,
                            RowMatrix& turned, RowMatrix& vertical) {
    const auto n = static_cast<Eigen::Index>(frames.size());
    horizontal.resize(n, 2 * p);
    turned.resize(n, 2 * p);
    vertical.resize(n, p);
    for (Eigen::Index i = 0; i < n; ++i) {
      const double* row = clouds.row(frames[static_cast<std::size_t>(i)]);
      for (int k = 0; k < p; ++k) {
        horizontal(i, k) = row[k];
        horizontal(i, p + k) = row[p + k];
        turned(i, k) = row[p + k];
        turned(i, p + k) = -row[k];
        vertical(i, k) = row[2 * p + k];
      }
    }
  };
  RowMatrix ah, at, av, bh, bt, bv;
  gathered(rows, ah, at, av);
  gathered(columns, bh, bt, bv);
  const RowMatrix along = ah * bh.transpose();
  const RowMatrix across = ah * bt.transpose();
  RowMatrix d = av * bv.transpose();
  for (Eigen::Index i = 0; i < d.rows(); ++i)
    for (Eigen::Index j = 0; j < d.cols(); ++j)
      d(i, j) = std::max(clouds.norms[rows[static_cast<std::size_t>(i)]] +
                             clouds.norms[columns[static_cast<std::size_t>(j)]] -
                             2.0 * (std::hypot(along(i, j), across(i, j)) + d(i, j)),
                         0.0);
  return d;
}

double whole_matrix_directed(const PoseClouds& clouds, FrameRange from, FrameRange to) {
  const std::vector<int> queries = evenly_spaced_frames(from, kPoseQueryFrames);
  const std::vector<int> samples = evenly_spaced_frames(to, kPoseReferenceFrames);
  const RowMatrix d = whole_matrix(clouds, queries, samples);
  const int count = static_cast<int>(samples.size());
  double sum = 0;
  for (std::size_t i = 0; i < queries.size(); ++i) {
    const double* to_samples = d.row(static_cast<Eigen::Index>(i)).data();
    const int starts = std::min(count, kPoseRefineCandidates);
    std::vector<int> order(static_cast<std::size_t>(count));
    for (int k = 0; k < count; ++k) order[k] = k;
    std::partial_sort(order.begin(), order.begin() + starts, order.end(), [&](int x, int y) {
      return to_samples[x] < to_samples[y] || (to_samples[x] == to_samples[y] && x < y);
    });
    double best = to_samples[order[0]];
    if (count != to.size()) {
      for (int k = 0; k < starts; ++k) {
        const int s = order[k];
        const int lo = samples[static_cast<std::size_t>(std::max(s - 1, 0))];
        const int hi = samples[static_cast<std::size_t>(std::min(s + 1, count - 1))];
        int at = samples[static_cast<std::size_t>(s)];
        double here = to_samples[s];
        for (int step = std::max(1, (hi - lo) / 4); step >= 1; step /= 2) {
          for (bool moved = true; moved;) {
            moved = false;
            for (int g : {at - step, at + step}) {
              if (g < lo || g > hi) continue;
              const double e = aligned_squared_distance(clouds, queries[i], clouds, g);
              if (e < here) here = e, at = g, moved = true;
            }
          }
        }
        best = std::min(best, here);
      }
    }
    sum += pose_distance_from_squared(best);
  }
  return sum / static_cast<double>(queries.size());
}

// The sampled C_pose computes only the distances its search needs (bounded
// by the triangle inequality), with the bits of Eigen's whole matrix: the
// same value, bit for bit, as the whole-matrix search, for durations of every
// size class of the product (rows and columns of every remainder modulo 4,
// short and sampled, dense and sparse).
TEST(PoseComplexity, SampledEqualsTheWholeMatrixSearchBitForBit) {
  DYNCOMIC_REQUIRE_SHARED_DATA();
  for (const char* file : {"cmu-131/131_03.bvh", "bandai-1/data/dataset-1_kick_normal_001.bvh"}) {
    SCOPED_TRACE(file);
    const Poses poses = testing::load_poses(::dyncomic::testing::shared_data_dir() / file);
    const BodyModel body = make_body_model(poses);
    const PoseClouds clouds = make_pose_clouds(poses, body);
    const int frames = poses.frame_count;
    int checked = 0;
    for (int first = 0; first + 24 < frames; first += std::max(frames / 12, 1)) {
      for (int length : {3, 8, 9, 10, 11, 12, 30, 61, 127, 130, 255, 258, 600}) {
        for (int other : {5, 9, 14, 21, 64, 131, 257, 259, 1000}) {
          const FrameRange a{first, std::min(first + length - 1, frames - 2)};
          const FrameRange b{a.last + 1, std::min(a.last + other, frames - 1)};
          if (++checked % 7 != 0) continue;  // a spread of the combinations, in bounded time
          SCOPED_TRACE(::testing::Message() << a.first << "-" << a.last << " / " << b.last);
          EXPECT_EQ(directed_pose_complexity(clouds, a, b), whole_matrix_directed(clouds, a, b));
          EXPECT_EQ(directed_pose_complexity(clouds, b, a), whole_matrix_directed(clouds, b, a));
        }
      }
    }
  }
}

}  // namespace
}  // namespace dyncomic
