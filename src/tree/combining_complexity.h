// The combining complexity of two adjacent durations (§5.2, Eq. 3–9).
#pragma once

#include <Eigen/Core>

#include "dyncomic/common/frame_range.h"
#include "dyncomic/snapshot/pose_distance.h"

namespace dyncomic {

// Eq. 9's weights. w1 and w2 are the paper's values for all its results
// (§5.2: w2 > w1 so that similar motions combine first, Fig. 3 bottom). w3 is
// ours, for our reading of the length term (length_term): w3 = w1 + w2, so
// that one doubling of a merged duration (well beyond τ) outweighs the
// largest difference of view and pose together. A node is then more complex
// than every node of less than half its duration, which keeps the tree
// balanced where pictures are alike and the comics of §6.1, which expand the
// most complex node first, splitting long panels first. Measured on a
// 10-minute motion (docs/method.md): at w3 = 1.5 the largest panel of every
// comic of 2 to 64 panels holds at most 2.2 times an even share; below it the
// bound of 3 holds or fails by the luck of ties (w3 = 0.5 and 1: 4.4 and 3.1
// at 32 panels; 0.75 and 1.25: 2.2).
inline constexpr double kPlaneWeight = 0.5;   // w1
inline constexpr double kPoseWeight = 1.0;    // w2
inline constexpr double kLengthWeight = 1.5;  // w3
// Eq. 7's spread σ1 (§5.2). It applies to C_pose in pose distance units
// (pose_distance.h), whose scale is calibrated so that σ1 = 0.03 spreads
// C'pose over [0, 1] (docs/method.md).
inline constexpr double kPoseSigma = 0.03;  // σ1
// The length term's scale τ in seconds: a merged duration well under τ costs
// little (C'length ≈ duration / (τ ln 2): 0.26 for a second, against C'pose
// differences of 0.1 to 0.5 between neighbouring strokes), and every doubling
// beyond it costs 1. 5 s is about ten strokes (leaves have a median of
// 0.5 s). Measured on the 184 real clips (docs/method.md): with τ = 3, 5, 7
// and 10 s, 0, 0, 1 and 6 of the 113 clips of 8 leaves or more have a comic of 4
// panels whose largest panel holds over 3 times an even share (72 with the
// printed Eq. 5 and 8); the shorter τ, the more the length outweighs the pose
// between single strokes. The 10-minute motion holds every bound from 2 to 10 s.
inline constexpr double kLengthScale = 5.0;  // τ, seconds

// C'plane (Eq. 3 and 6; Eq. 3 is printed garbled, docs/method.md says how we
// read it): the angle between the two view directions over 90°, capped at 1.
double plane_term(const Eigen::Vector3d& view_a, const Eigen::Vector3d& view_b);

// C'length (Eq. 5 and 8 as we read them, docs/method.md): the merged
// duration ‖a‖ + ‖b‖ in doublings of τ, log2(1 + (‖a‖ + ‖b‖) / τ), durations in
// seconds so that the result does not depend on the frame rate. §5.2 wants
// the term to choose "the pair with the shorter durations" when pictures are
// alike and to "maintain the balance of the binary tree"; the printed
// 1 − exp(−σ2 |‖a‖ − ‖b‖|) does neither at any length beyond a few seconds
// (it is about 1 for 3 s and for 3,000 s), and a merged duration that is not
// read on a log scale either saturates or swamps the pose term. Unbounded:
// ≥ 0, 1 at τ, 6.9 for 10 minutes.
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
  // length of the motion overall. Only the query × sample distances that
  // can be among the nearest are computed (a triangle-inequality bound from
  // the previous query prunes the rest), with the bits of the whole matrix
  // (docs/method.md, "C_pose: sampled").
  kSampled,
};
// See kSampled. The error against kExact is measured by
// bench/tree/tree_calibration and reported in docs/method.md: on the 1,523
// merges of the bandai-1 trees 0.006% on average (max 1.3%), the same tree on
// all 174 files; on the 9,193-frame first eighth of the 10-minute cmu-131
// motion 0.12% of the summed C_pose, the same tree. More reference frames than query
// frames: an error in finding the nearest frame biases the sum one way, an
// error in sampling the mean averages out.
inline constexpr int kPoseQueryFrames = 128;
inline constexpr int kPoseReferenceFrames = 256;
// The local search starts from this many nearest samples: a long duration
// holds a similar pose once per step, and the nearest of those need not be
// next to the nearest sample (1 start: 0.74% error on the eighth above; 4:
// 0.18% at 256 reference frames).
inline constexpr int kPoseRefineCandidates = 4;

// C_pose (Eq. 4): directed_pose_complexity(a, b) + directed_pose_complexity(b, a).
double pose_complexity(const PoseClouds& clouds, FrameRange a, FrameRange b,
                       PoseComplexityMethod method = PoseComplexityMethod::kSampled);
// One of Eq. 4's two sums: the mean over the frames of `from` of the pose
// distance to the nearest frame of `to`.
double directed_pose_complexity(const PoseClouds& clouds, FrameRange from, FrameRange to,
                                PoseComplexityMethod method = PoseComplexityMethod::kSampled);

// Eq. 9 and its parts.
struct CombiningComplexity {
  double plane = 0, pose = 0;  // C'plane, C'pose in [0, 1]
  double length = 0;           // C'length ≥ 0 (unbounded, see length_term)
  double raw_pose = 0;         // C_pose, pose distance units
  double total = 0;            // w1 C'plane + w2 C'pose + w3 C'length
};
CombiningComplexity combining_complexity(
    const Eigen::Vector3d& view_a, FrameRange a, const Eigen::Vector3d& view_b, FrameRange b,
    const PoseClouds& clouds, double frame_time,
    PoseComplexityMethod method = PoseComplexityMethod::kSampled);
// Eq. 9 from a C_pose computed apart (the tree builder computes C_pose and
// the views on several threads): combining_complexity(...) is
// combine_terms(view_a, a, view_b, b, pose_complexity(clouds, a, b, method),
// frame_time), bit for bit.
CombiningComplexity combine_terms(const Eigen::Vector3d& view_a, FrameRange a,
                                  const Eigen::Vector3d& view_b, FrameRange b,
                                  double raw_pose_complexity, double frame_time);

}  // namespace dyncomic
