// Leaf segments: cutting a motion into short monotonic motions (§5.1).
#pragma once

#include <vector>

#include "dyncomic/common/frame_range.h"
#include "dyncomic/motion/poses.h"
#include "dyncomic/snapshot/body_model.h"

namespace dyncomic {

// Consecutive ranges tiling frames [0, poses.frame_count): cut where the total
// joint speed, lightly smoothed, has a local minimum, subject to a minimum
// segment duration. `body` is make_body_model(poses) (BodyAnalysis::body).
// Throws RequestError for poses that are not normalised (require_normalized).
//
// Choi et al. 2012's rule as §5.1 states it, made robust for real captures
// (the constants and their reasoning are in segmentation.cpp):
// - speed: the mean speed of the body points (BodyModel weights), in body
//   heights per second, so skeletons of any size and joint count compare,
//   with the body's travel along the floor taken out (it adds alike to every
//   joint and hides the dips between steps; docs/method.md);
// - a minimum is a cut only if the speed really dips there: by at least
//   kMinDipSpeed and kMinDipFraction of the lower neighbouring peak
//   (topological persistence), so sensor jitter during a still stretch
//   makes no cuts and a long still stretch stays one segment;
// - no segment shorter than a third of the motion's tempo (the median
//   spacing of those dips), and never shorter than kMinSegmentSeconds;
// - with several subjects (§5.1, Fig. 7), also where they come into contact
//   or part.
// A motion of one frame, or one that never dips, is a single segment. The
// last frame of each segment is a speed minimum: the extreme pose of a
// monotonic stroke, the natural key pose of §4.2.
std::vector<FrameRange> segment_monotonic(const Poses& poses, const BodyModel& body);

// The speed signal the cuts are taken from: per frame, the weighted mean
// speed of the body points relative to the body's travel along the floor,
// in body heights per second, smoothed with a Gaussian of 0.05 s. For tests
// and calibration.
std::vector<double> smoothed_body_speed(const Poses& poses, const BodyModel& body);

}  // namespace dyncomic
