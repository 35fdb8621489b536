// The combining complexity of two adjacent durations (§5.2, Eq. 3–9).
#pragma once

#include <Eigen/Core>

#include "dyncomic/common/frame_range.h"
#include "dyncomic/snapshot/pose_distance.h"

namespace dyncomic {

// Eq. 9's weights as the paper uses them for all its results (§5.2: w2 > w1
// so that similar motions combine first, Fig. 3 bottom; w3 small so that the
// length only decides between otherwise alike pairs).
inline constexpr double kPlaneWeight = 0.5;    // w1
inline constexpr double kPoseWeight = 1.0;     // w2
inline constexpr double kLengthWeight = 0.01;  // w3
// Eq. 7 and 8's spreads (§5.2). σ1 applies to C_pose in pose distance units
// (pose_distance.h), whose scale is calibrated so that σ1 = 0.03 spreads
// C'pose over [0, 1] (docs/method.md); σ2 = 1 applies to C_length in seconds.
inline constexpr double kPoseSigma = 0.03;   // σ1
inline constexpr double kLengthSigma = 1.0;  // σ2, per second

// C'plane (Eq. 3 and 6; Eq. 3 is printed garbled, docs/method.md says how we
// read it): the angle between the two view directions over 90°, capped at 1.
double plane_term(const Eigen::Vector3d& view_a, const Eigen::Vector3d& view_b);

// C'length (Eq. 5 and 8): 1 − exp(−σ2 |‖a‖ − ‖b‖|), durations in seconds so
// that the result does not depend on the frame rate.
double length_term(FrameRange a, FrameRange b, double frame_time);

// C'pose (Eq. 7) from C_pose: 1 − exp(−σ1 C_pose).
double pose_term(double pose_complexity);

// How C_pose (Eq. 4) is evaluated.
enum class PoseComplexityMethod {
  // Every frame of each duration against every frame of the other:
  // O(‖a‖·‖b‖), for reference and calibration.
  kExact,
  // At most kPoseQueryFrames evenly spaced frames of each duration are
  // compared (Eq. 4 averages over frames, so they estimate the mean), each
  // against at most kPoseReferenceFrames evenly spaced frames of the other;
  // then a local search (steps halving down to one frame) between the
  // neighbours of each of the kPoseRefineCandidates nearest of those finds
  // the nearest frame (poses change smoothly from frame to frame, so it lies
  // next to a near sample). Exact for durations of up to 128 frames against
  // durations of up to 256; a bounded cost per pair, so near-linear in the
  // length of the motion overall.
  kSampled,
};
// See kSampled. The error against kExact is measured by
// bench/tree/tree_calibration and reported in docs/method.md: on the 1,523
// merges of the bandai-1 trees 0.06% on average (max 2.6%), the same tree on
// 173 of the 174 files; on the 9,193-frame first eighth of the 10-minute
// cmu-131 motion 0.18% of the summed C_pose. More reference frames than query
// frames: an error in finding the nearest frame biases the sum one way, an
// error in sampling the mean averages out.
inline constexpr int kPoseQueryFrames = 128;
inline constexpr int kPoseReferenceFrames = 256;
// The local search starts from this many nearest samples: a long duration
// holds a similar pose once per step, and the nearest of those need not be
// next to the nearest sample (1 start: 0.74% error on the eighth above; 4:
// 0.18% at 256 reference frames).
inline constexpr int kPoseRefineCandidates = 4;

double pose_complexity(const PoseClouds& clouds, FrameRange a, FrameRange b,
                       PoseComplexityMethod method = PoseComplexityMethod::kSampled);

// Eq. 9 and its parts.
struct CombiningComplexity {
  double plane = 0, pose = 0, length = 0;  // C'plane, C'pose, C'length in [0, 1]
  double raw_pose = 0;                     // C_pose, pose distance units
  double total = 0;                        // w1 C'plane + w2 C'pose + w3 C'length
};
CombiningComplexity combining_complexity(
    const Eigen::Vector3d& view_a, FrameRange a, const Eigen::Vector3d& view_b, FrameRange b,
    const PoseClouds& clouds, double frame_time,
    PoseComplexityMethod method = PoseComplexityMethod::kSampled);

}  // namespace dyncomic
