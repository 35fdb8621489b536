#include "dyncomic/snapshot/segmentation.h"

#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "snapshot/test_poses.h"
#include "support/shared_data.h"

namespace dyncomic {
namespace {

using testing::blank_poses;
using testing::figure_names;
using testing::figure_parents;
using testing::set_figure;

void expect_tiling(const std::vector<FrameRange>& segments, int frame_count) {
  ASSERT_FALSE(segments.empty());
  EXPECT_EQ(segments.front().first, 0);
  EXPECT_EQ(segments.back().last, frame_count - 1);
  for (std::size_t i = 0; i < segments.size(); ++i) {
    EXPECT_LE(segments[i].first, segments[i].last);
    if (i > 0) {
      EXPECT_EQ(segments[i].first, segments[i - 1].last + 1);
    }
  }
}

// Smooth back-and-forth between `turns` (frames where every moving joint
// reverses direction): arms swing between 0.2 and 1.4 rad and the knee
// lifts, with cosine easing, so the speed falls to zero at each turn. The
// figure also travels along +z at a steady 1 m/s, which must not hide them.
Poses reversing_motion(const std::vector<int>& turns) {
  Poses poses = blank_poses(figure_names(), figure_parents(), turns.back() + 1);
  for (std::size_t k = 0; k + 1 < turns.size(); ++k) {
    for (int f = turns[k]; f <= turns[k + 1]; ++f) {
      const double t = double(f - turns[k]) / (turns[k + 1] - turns[k]);
      const double ease = 0.5 - 0.5 * std::cos(std::numbers::pi * t);  // 0 → 1, still at both ends
      const double phase = k % 2 == 0 ? ease : 1.0 - ease;
      set_figure(poses, f, Eigen::Vector3d(0, 0.95, f * poses.frame_time), 0.2 + 1.2 * phase,
                 0.8 * phase);
    }
  }
  return poses;
}

TEST(Segmentation, CutsWhereJointsReverseDirection) {
  // Strokes of 0.42–1 s at 60 fps, irregular on purpose.
  const std::vector<int> turns{0, 40, 85, 110, 170, 215, 260, 299};
  const Poses poses = reversing_motion(turns);
  const std::vector<FrameRange> segments = segment_monotonic(poses, make_body_model(poses));
  expect_tiling(segments, poses.frame_count);
  ASSERT_EQ(segments.size(), turns.size() - 1);
  for (std::size_t k = 0; k + 1 < segments.size(); ++k) {
    SCOPED_TRACE(k);
    EXPECT_NEAR(segments[k].last, turns[k + 1], 3);
  }
}

TEST(Segmentation, SameCutsAtAnyFrameRateAndUnit) {
  // The reversals at 120 fps, in centimetres: cuts at the same instants.
  const std::vector<int> turns{0, 80, 170, 220, 340, 430, 520, 598};
  Poses poses = reversing_motion(turns);
  poses.frame_time = 1.0 / 120;
  for (auto& p : poses.positions) p *= 100.0;
  poses.body_height *= 100.0;
  const std::vector<FrameRange> segments = segment_monotonic(poses, make_body_model(poses));
  ASSERT_EQ(segments.size(), turns.size() - 1);
  for (std::size_t k = 0; k + 1 < segments.size(); ++k)
    EXPECT_NEAR(segments[k].last, turns[k + 1], 6);
}

TEST(Segmentation, StillStretchWithJitterStaysOneSegment) {
  // Five seconds of standing with a millimetre of deterministic sensor jitter.
  Poses poses = blank_poses(figure_names(), figure_parents(), 300);
  for (int f = 0; f < poses.frame_count; ++f) {
    set_figure(poses, f, Eigen::Vector3d(0, 0.95, 0), 0.3);
    for (int j = 0; j < poses.joint_count(); ++j)
      testing::position(poses, f, j) +=
          0.001 * Eigen::Vector3d(std::sin(f * 2.1 + j), std::sin(f * 3.7 + 2 * j),
                                  std::sin(f * 5.3 + 3 * j));
  }
  const std::vector<FrameRange> segments = segment_monotonic(poses, make_body_model(poses));
  ASSERT_EQ(segments.size(), 1u);
  EXPECT_EQ(segments[0], (FrameRange{0, 299}));
}

TEST(Segmentation, TinyMotionsAreOneSegment) {
  for (int frames : {1, 2, 3}) {
    SCOPED_TRACE(frames);
    Poses poses = blank_poses(figure_names(), figure_parents(), frames);
    for (int f = 0; f < frames; ++f) set_figure(poses, f, Eigen::Vector3d(0, 0.95, 0.1 * f), 0.3);
    const std::vector<FrameRange> segments = segment_monotonic(poses, make_body_model(poses));
    ASSERT_EQ(segments.size(), 1u);
    EXPECT_EQ(segments[0], (FrameRange{0, frames - 1}));
  }
}

TEST(Segmentation, CutsWhereTwoSubjectsTouchAndPart) {
  // Subject A stands still with its arms spread; subject B glides past at a
  // steady 0.5 m/s so that its left hand brushes A's right hand: the only
  // events are the touch and the parting.
  std::vector<std::string> names = figure_names();
  std::vector<int> parents = figure_parents();
  for (const auto& name : figure_names()) names.push_back("b_" + name);
  for (int p : figure_parents()) parents.push_back(p < 0 ? -1 : p + 10);
  Poses poses = blank_poses(names, parents, 400);
  for (int j = 10; j < 20; ++j) poses.subject[j] = 1;
  for (int f = 0; f < poses.frame_count; ++f) {
    // B's figure is posed in joints 0..9 and moved to 10..19, then A's posed.
    // B's left hand passes 6 cm beside A's right hand.
    set_figure(poses, f, Eigen::Vector3d(-1.18, 0.95, -2.0 + 0.5 * f * poses.frame_time), 1.2);
    for (int j = 0; j < 10; ++j)
      std::swap(testing::position(poses, f, j), testing::position(poses, f, j + 10));
    set_figure(poses, f, Eigen::Vector3d(0, 0.95, 0), 1.2);
  }
  // Frames of contact, straight from the geometry.
  const double reach = 0.06 * poses.body_height;
  int first_touch = -1, last_touch = -1;
  for (int f = 0; f < poses.frame_count; ++f) {
    double nearest = 1e9;
    for (int a = 0; a < 10; ++a)
      for (int b = 10; b < 20; ++b)
        nearest = std::min(nearest, (poses.at(f, a) - poses.at(f, b)).norm());
    if (nearest <= reach) {
      if (first_touch < 0) first_touch = f;
      last_touch = f;
    }
  }
  ASSERT_GT(first_touch, 0);
  ASSERT_LT(last_touch, poses.frame_count - 1);
  const std::vector<FrameRange> segments = segment_monotonic(poses, make_body_model(poses));
  expect_tiling(segments, poses.frame_count);
  std::vector<int> cuts;
  for (std::size_t k = 0; k + 1 < segments.size(); ++k) cuts.push_back(segments[k].last);
  EXPECT_EQ(cuts, (std::vector<int>{first_touch - 1, last_touch}));
}

TEST(Segmentation, RealWalksAreCutIntoSteps) {
  DYNCOMIC_REQUIRE_SHARED_DATA();
  // Every walk of bandai-1 is cut about once per step: the median segment
  // lasts 0.25–1 s (a brisk step takes a quarter of a second, walk_sad_002's
  // dragging steps almost a second).
  int walks = 0;
  for (const auto& path : ::dyncomic::testing::shared_bvh_files("bandai-1")) {
    if (path.filename().string().find("_walk_") == std::string::npos) continue;
    SCOPED_TRACE(path.filename().string());
    const Poses poses = testing::load_poses(path);
    const std::vector<FrameRange> segments = segment_monotonic(poses, make_body_model(poses));
    expect_tiling(segments, poses.frame_count);
    std::vector<double> seconds;
    for (const auto& s : segments) seconds.push_back(s.size() * poses.frame_time);
    std::nth_element(seconds.begin(), seconds.begin() + seconds.size() / 2, seconds.end());
    EXPECT_GE(seconds[seconds.size() / 2], 0.25);
    EXPECT_LE(seconds[seconds.size() / 2], 1.0);
    ++walks;
  }
  EXPECT_EQ(walks, 30);
}

TEST(Segmentation, LongStillStartOfARealDanceIsOneSegment) {
  DYNCOMIC_REQUIRE_SHARED_DATA();
  // dance-short_normal_001 stands still for its first 9 seconds (the speed
  // stays below 0.04 body heights per second until frame 270).
  const auto path =
      ::dyncomic::testing::shared_data_dir() / "bandai-1/data/dataset-1_dance-short_normal_001.bvh";
  const Poses poses = testing::load_poses(path);
  const std::vector<double> speed = smoothed_body_speed(poses, make_body_model(poses));
  for (int f = 0; f < 260; ++f) ASSERT_LT(speed[f], 0.04) << f;
  const std::vector<FrameRange> segments = segment_monotonic(poses, make_body_model(poses));
  EXPECT_GE(segments.front().last, 260);
}

}  // namespace
}  // namespace dyncomic
