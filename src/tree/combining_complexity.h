// The combining complexity of two adjacent durations (§5.2, Eq. 3–9).
#pragma once

#include <Eigen/Core>

#include "snapshot/frame_range.h"
#include "snapshot/pose_distance.h"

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
inline constexpr double kPoseSigma = 0.03;    // σ1
inline constexpr double kLengthSigma = 1.0;   // σ2, per second

// C'plane (Eq. 3 and 6; Eq. 3 is printed garbled, we read it as DESIGN §3.4
// does): the angle between the two view directions over 90°, capped at 1.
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
  // against at most kPoseReferenceFrames evenly spaced frames of the other,
  // after which a local search (steps halving down to one frame) between the
  // neighbours of the best of those refines it (poses change smoothly from
  // frame to frame, so the nearest frame lies next to the nearest sample). Exact for durations of up
  // to that many frames; near-linear in the length of the motion overall.
  kSampled,
};
// See kSampled. The error against kExact on the bandai-1 trees is measured by
// bench/tree/pose_complexity_error and reported in docs/method.md.
inline constexpr int kPoseQueryFrames = 128;
inline constexpr int kPoseReferenceFrames = 128;

// C_pose of Eq. 4 between adjacent (or any) durations a and b, in pose
// distance units: each frame's distance to its nearest frame of the other
// duration, averaged over the frames, summed for both directions. `clouds`
// holds every frame of the motion (row f = frame f).
double pose_complexity(const PoseClouds& clouds, FrameRange a, FrameRange b,
                       PoseComplexityMethod method = PoseComplexityMethod::kSampled);

// Eq. 9 and its parts.
struct CombiningComplexity {
  double plane = 0, pose = 0, length = 0;  // C'plane, C'pose, C'length in [0, 1]
  double raw_pose = 0;                     // C_pose, pose distance units
  double total = 0;                        // w1 C'plane + w2 C'pose + w3 C'length
};
CombiningComplexity combining_complexity(const Eigen::Vector3d& view_a, FrameRange a,
                                         const Eigen::Vector3d& view_b, FrameRange b,
                                         const PoseClouds& clouds, double frame_time,
                                         PoseComplexityMethod method = PoseComplexityMethod::kSampled);

}  // namespace dyncomic
