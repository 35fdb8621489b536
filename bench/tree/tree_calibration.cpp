// Calibration and accuracy report for the tree stage (docs/method.md).
//
//   tree_calibration FILE.bvh...   (e.g. ../shared/data/bandai-1/data/*.bvh)
//
// Over the internal nodes of the trees of all files it prints how C_pose,
// C'pose, C'plane, C'length and C are distributed (quantiles), how they
// change from the first merges to the last (similar motions should combine
// first, §5.2), and the pose distances between neighbouring key-frame pool
// poses (for kKeyPoseMinDistance). It then builds every tree a second time
// with the exact C_pose and reports the sampled C_pose's error against it
// and how many trees come out the same.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "dyncomic/motion/load.h"
#include "dyncomic/snapshot/body_model.h"
#include "dyncomic/snapshot/pose_distance.h"
#include "dyncomic/tree/combining_complexity.h"
#include "dyncomic/tree/tree_builder.h"

namespace {

using namespace dyncomic;

double quantile(std::vector<double> values, double q) {
  if (values.empty()) return NAN;
  std::sort(values.begin(), values.end());
  const double position = q * static_cast<double>(values.size() - 1);
  const auto low = static_cast<std::size_t>(std::floor(position));
  const auto high = std::min(low + 1, values.size() - 1);
  return values[low] + (position - static_cast<double>(low)) * (values[high] - values[low]);
}

void print_quantiles(const char* name, const std::vector<double>& values) {
  std::printf(
      "  %-22s n=%5zu  min %7.3f  p10 %7.3f  p25 %7.3f  median %7.3f  p75 %7.3f  p90 %7.3f  max "
      "%7.3f\n",
      name, values.size(), quantile(values, 0), quantile(values, 0.1), quantile(values, 0.25),
      quantile(values, 0.5), quantile(values, 0.75), quantile(values, 0.9), quantile(values, 1));
}

double mean(const std::vector<double>& values) {
  double sum = 0;
  for (double v : values) sum += v;
  return values.empty() ? NAN : sum / static_cast<double>(values.size());
}

// The same hierarchy: the same durations (the leaves are the same segments, so
// the same set of merged durations is the same tree, whatever order the merges
// came in).
bool same_shape(const SnapshotTree& a, const SnapshotTree& b) {
  if (a.nodes.size() != b.nodes.size()) return false;
  std::vector<std::pair<int, int>> ra, rb;
  for (const SnapshotNode& node : a.nodes)
    ra.emplace_back(node.snapshot.range.first, node.snapshot.range.last);
  for (const SnapshotNode& node : b.nodes)
    rb.emplace_back(node.snapshot.range.first, node.snapshot.range.last);
  std::sort(ra.begin(), ra.end());
  std::sort(rb.begin(), rb.end());
  return ra == rb;
}

// Relative errors are reported for merges whose exact C_pose is at least this
// many units: a long motion that repeats its clips exactly has merges whose
// exact C_pose is nearly 0 (every frame has a copy on the other side), where
// any near miss is a huge relative error of a term that is 0 in C. The
// absolute error of C'pose, the part of C it makes, covers all merges.
constexpr double kRelativeErrorFloor = 1.0;

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s FILE.bvh...\n", argv[0]);
    return 2;
  }
  std::vector<double> raw_pose, pose, plane, length, total;
  std::array<std::vector<double>, 4> pose_by_stage, plane_by_stage, total_by_stage;
  std::vector<double> pool_next, pool_second;
  std::vector<double> relative_error, relative_error_large, pose_term_error;
  double summed_exact = 0, summed_error = 0;
  int files = 0, same = 0, nodes_approximated = 0;
  long shared_ranges = 0, internal_ranges = 0;
  double seconds_sampled = 0, seconds_exact = 0;

  for (int a = 1; a < argc; ++a) {
    const Poses poses = load_motion(argv[a]).poses;
    ++files;
    auto t0 = std::chrono::steady_clock::now();
    const SnapshotTree tree = build_snapshot_tree(poses, analyze_body(poses));
    auto t1 = std::chrono::steady_clock::now();
    const SnapshotTree exact =
        build_snapshot_tree(poses, analyze_body(poses), TreeOptions{PoseComplexityMethod::kExact});
    auto t2 = std::chrono::steady_clock::now();
    seconds_sampled += std::chrono::duration<double>(t1 - t0).count();
    seconds_exact += std::chrono::duration<double>(t2 - t1).count();
    same += same_shape(tree, exact);
    {
      std::vector<std::pair<int, int>> exact_ranges;
      for (const SnapshotNode& node : exact.nodes)
        exact_ranges.emplace_back(node.snapshot.range.first, node.snapshot.range.last);
      std::sort(exact_ranges.begin(), exact_ranges.end());
      for (int i = tree.leaf_count(); i < static_cast<int>(tree.nodes.size()); ++i) {
        const FrameRange r = tree.nodes[i].snapshot.range;
        shared_ranges += std::binary_search(exact_ranges.begin(), exact_ranges.end(),
                                            std::make_pair(r.first, r.last));
        ++internal_ranges;
      }
    }

    const int internal = static_cast<int>(tree.nodes.size()) - tree.leaf_count();
    for (int i = tree.leaf_count(), k = 0; i < static_cast<int>(tree.nodes.size()); ++i, ++k) {
      const SnapshotNode& node = tree.nodes[i];
      raw_pose.push_back(node.raw_pose_complexity);
      pose.push_back(node.pose_term);
      plane.push_back(node.plane_term);
      length.push_back(node.length_term);
      total.push_back(*node.complexity);
      const int stage = std::min(3, 4 * k / std::max(internal, 1));
      pose_by_stage[stage].push_back(node.pose_term);
      plane_by_stage[stage].push_back(node.plane_term);
      total_by_stage[stage].push_back(*node.complexity);
    }

    // Sampled against exact C_pose, on the exact tree's merges.
    const BodyModel body = make_body_model(poses);
    const PoseClouds clouds = make_pose_clouds(poses, body);
    for (int i = exact.leaf_count(); i < static_cast<int>(exact.nodes.size()); ++i) {
      const SnapshotNode& node = exact.nodes[i];
      const FrameRange left = exact.nodes[node.children[0]].snapshot.range;
      const FrameRange right = exact.nodes[node.children[1]].snapshot.range;
      const double e = node.raw_pose_complexity;
      const double s = pose_complexity(clouds, left, right, PoseComplexityMethod::kSampled);
      pose_term_error.push_back(std::abs(pose_term(s) - pose_term(e)));
      summed_exact += e;
      summed_error += std::abs(s - e);
      if (e < kRelativeErrorFloor) continue;
      relative_error.push_back(std::abs(s - e) / e);
      if (left.size() > kPoseQueryFrames || right.size() > kPoseQueryFrames) {
        relative_error_large.push_back(std::abs(s - e) / e);
        ++nodes_approximated;
      }
    }

    // Neighbouring pool poses.
    for (std::size_t k = 0; k + 1 < tree.key_frame_pool.size(); ++k) {
      pool_next.push_back(
          pose_distance(poses, body, tree.key_frame_pool[k], tree.key_frame_pool[k + 1]));
      if (k + 2 < tree.key_frame_pool.size())
        pool_second.push_back(
            pose_distance(poses, body, tree.key_frame_pool[k], tree.key_frame_pool[k + 2]));
    }
  }

  std::printf("%d files; internal nodes: %zu\n", files, total.size());
  std::printf("Terms over all internal nodes (merges):\n");
  print_quantiles("C_pose (units)", raw_pose);
  print_quantiles("C'pose", pose);
  print_quantiles("C'plane", plane);
  print_quantiles("C'length", length);
  print_quantiles("C", total);
  {
    const double p = kPlaneWeight * mean(plane), q = kPoseWeight * mean(pose),
                 l = kLengthWeight * mean(length), c = mean(total);
    int pose_largest = 0;
    for (std::size_t i = 0; i < total.size(); ++i)
      pose_largest += kPoseWeight * pose[i] >= kPlaneWeight * plane[i] &&
                      kPoseWeight * pose[i] >= kLengthWeight * length[i];
    std::printf(
        "Mean contributions to C: w1 C'plane %.3f (%.0f%%), w2 C'pose %.3f (%.0f%%), "
        "w3 C'length %.4f (%.1f%%); w2 C'pose the largest term in %.0f%% of merges\n",
        p, 100 * p / c, q, 100 * q / c, l, 100 * l / c,
        100.0 * pose_largest / static_cast<double>(total.size()));
  }
  std::printf(
      "By merge order (quarters of each tree's merges, first to last): mean C'pose / C'plane / "
      "C\n");
  for (int s = 0; s < 4; ++s)
    std::printf("  quarter %d: %.3f / %.3f / %.3f\n", s + 1, mean(pose_by_stage[s]),
                mean(plane_by_stage[s]), mean(total_by_stage[s]));
  std::printf("Pose distance between key-frame pool poses (units):\n");
  print_quantiles("next pool pose", pool_next);
  print_quantiles("second-next pool pose", pool_second);
  std::printf("Sampled C_pose against exact, on the exact trees' merges:\n");
  std::printf(
      "  all %zu merges: C'pose off by %.5f on average, at most %.5f; summed C_pose off by "
      "%.4f%%\n",
      pose_term_error.size(), mean(pose_term_error), quantile(pose_term_error, 1),
      100 * summed_error / summed_exact);
  std::printf("  merges of exact C_pose >= %g (%zu): mean relative error %.4f%%, max %.4f%%\n",
              kRelativeErrorFloor, relative_error.size(), 100 * mean(relative_error),
              100 * quantile(relative_error, 1));
  std::printf("    of which with a side over %d frames (%d): mean %.4f%%, p90 %.4f%%, max %.4f%%\n",
              kPoseQueryFrames, nodes_approximated, 100 * mean(relative_error_large),
              100 * quantile(relative_error_large, 0.9), 100 * quantile(relative_error_large, 1));
  std::printf(
      "  same tree (the same durations): %d of %d files (%.1f%%); %ld of %ld internal nodes "
      "(%.1f%%) cover a "
      "duration the exact tree also has\n",
      same, files, 100.0 * same / files, shared_ranges, internal_ranges,
      100.0 * static_cast<double>(shared_ranges) / static_cast<double>(internal_ranges));
  std::printf("  time: sampled %.2f s, exact %.2f s in all\n", seconds_sampled, seconds_exact);
  return 0;
}
