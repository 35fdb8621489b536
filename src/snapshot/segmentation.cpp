#include "dyncomic/snapshot/segmentation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <set>
#include <tuple>

#include "dyncomic/motion/normalize.h"

namespace dyncomic {
namespace {

// Velocities are central differences over ±1/60 s (at least one frame each
// way): at 120 fps this spans 2 frames each side, which keeps marker jitter of
// a millimetre from dominating the speed of a standing body, while a stroke
// (a tenth of a second or more) is untouched.
constexpr double kVelocityHalfSpanSeconds = 1.0 / 60.0;
// "Lightly smoothed" (docs/method.md, "Leaf segments"): a Gaussian of 0.05 s. Strokes of human
// motion last 0.2–1 s, so their speed minima survive; the frame-to-frame
// wobble of the speed does not.
constexpr double kSpeedSmoothingSeconds = 0.05;
// A speed minimum is a cut only where the speed dips by at least this much
// (body heights per second; 0.03 h/s is 5 cm/s on a 1.7 m body) below the
// lower of the two peaks around it, ...
constexpr double kMinDipSpeed = 0.03;
// ... and by at least this fraction of that peak, so that the wobble of a
// fast movement is no cut. Real strokes dip far deeper (a walk's speed
// halves between steps, 0.42 to 0.21 h/s in cmu-cc 002_01), shallower ones
// are strokes too: at 15% bandai-1 loses 7% of its leaves (1,581 for
// 1,697), at 25% 21%, merging strokes of its dances and gestures.
constexpr double kMinDipFraction = 0.05;
// No segment is shorter than this fraction of the motion's tempo (the median
// duration between the dips above): a fast dance keeps its quick strokes, a
// slow walk is not chopped at every wobble of a step.
constexpr double kMinSegmentTempoFraction = 1.0 / 3.0;
// ... nor shorter than this, whatever the tempo: 0.1 s is below the shortest
// stroke a person makes on purpose.
constexpr double kMinSegmentSeconds = 0.1;
// Two subjects are in contact when body points of both come this close
// (body heights; 0.06 h is 10 cm on a 1.7 m body: joints sit inside limbs
// that are about that thick).
constexpr double kContactDistance = 0.06;

std::vector<double> raw_speed(const Poses& poses, const BodyModel& body) {
  const int frames = poses.frame_count;
  std::vector<double> speed(static_cast<std::size_t>(frames), 0.0);
  if (frames < 2) return speed;
  const int half =
      std::max(1, static_cast<int>(std::lround(kVelocityHalfSpanSeconds / poses.frame_time)));
  const double scale = 1.0 / (poses.body_height * poses.frame_time);
  std::vector<Eigen::Vector3d> moves(static_cast<std::size_t>(body.point_count()));
  for (int f = 0; f < frames; ++f) {
    const int lo = std::max(0, f - half), hi = std::min(frames - 1, f + half);
    // The body's travel along the floor (weighted centroid) is taken out:
    // it adds alike to every joint and hides the dips between strokes.
    Eigen::Vector3d travel = Eigen::Vector3d::Zero();
    for (int k = 0; k < body.point_count(); ++k) {
      const int j = body.points[k];
      moves[k] = poses.at(hi, j) - poses.at(lo, j);
      travel += body.weights[k] * moves[k];
    }
    travel.y() = 0;
    double sum = 0;
    for (int k = 0; k < body.point_count(); ++k)
      sum += body.weights[k] * (moves[k] - travel).norm();
    speed[f] = sum * scale / (hi - lo);
  }
  return speed;
}

std::vector<double> gaussian_smooth(const std::vector<double>& signal, double sigma_frames) {
  if (sigma_frames < 0.5 || signal.size() < 3) return signal;
  const int radius = static_cast<int>(std::ceil(3.0 * sigma_frames));
  std::vector<double> kernel(static_cast<std::size_t>(2 * radius + 1));
  for (int i = -radius; i <= radius; ++i)
    kernel[i + radius] = std::exp(-0.5 * (i * i) / (sigma_frames * sigma_frames));
  const int n = static_cast<int>(signal.size());
  std::vector<double> out(signal.size());
  for (int f = 0; f < n; ++f) {
    double sum = 0, weight = 0;
    for (int i = std::max(-radius, -f); i <= std::min(radius, n - 1 - f); ++i) {
      sum += kernel[i + radius] * signal[f + i];
      weight += kernel[i + radius];
    }
    out[f] = sum / weight;
  }
  return out;
}

// Frames where two subjects start or stop touching: cut after each.
std::vector<int> contact_cuts(const Poses& poses, const BodyModel& body, int min_frames) {
  std::vector<int> cuts;
  if (body.subject_count < 2) return cuts;
  const double threshold = kContactDistance * poses.body_height;
  const double threshold2 = threshold * threshold;
  std::vector<std::uint8_t> contact(static_cast<std::size_t>(poses.frame_count), 0);
  for (int f = 0; f < poses.frame_count; ++f) {
    for (int a = 0; a < body.point_count() && !contact[f]; ++a) {
      for (int b = a + 1; b < body.point_count(); ++b) {
        if (body.point_subject[a] == body.point_subject[b]) continue;
        if ((poses.at(f, body.points[a]) - poses.at(f, body.points[b])).squaredNorm() <=
            threshold2) {
          contact[f] = 1;
          break;
        }
      }
    }
  }
  // Debounce: a touch or a gap shorter than a segment may be is no event.
  for (int f = 0; f < poses.frame_count;) {
    int g = f;
    while (g + 1 < poses.frame_count && contact[g + 1] == contact[f]) ++g;
    if (g - f + 1 < min_frames && f > 0 && g + 1 < poses.frame_count)
      std::fill(contact.begin() + f, contact.begin() + g + 1, contact[f - 1]);
    f = g + 1;
  }
  for (int f = 0; f + 1 < poses.frame_count; ++f)
    if (contact[f] != contact[f + 1]) cuts.push_back(f);
  return cuts;
}

// A cut after frame `frame` (the last frame of the segment before it).
struct Cut {
  int frame = 0;
  bool forced = false;  // contact event: never removed
  double left_peak = 0, right_peak = 0;
  int prev = -1, next = -1;  // neighbouring live cuts
  bool live = true;
  int version = 0;
};

// How far a cut's dip falls short of being significant (negative: drop it).
double dip_excess(const Cut& cut, double speed) {
  const double peak = std::min(cut.left_peak, cut.right_peak);
  return (peak - speed) - std::max(kMinDipSpeed, kMinDipFraction * peak);
}

}  // namespace

std::vector<double> smoothed_body_speed(const Poses& poses, const BodyModel& body) {
  require_normalized(poses);
  return gaussian_smooth(raw_speed(poses, body), kSpeedSmoothingSeconds / poses.frame_time);
}

std::vector<FrameRange> segment_monotonic(const Poses& poses, const BodyModel& body) {
  require_normalized(poses);
  const int frames = poses.frame_count;
  if (frames < 3) return {FrameRange{0, frames - 1}};
  const std::vector<double> speed =
      gaussian_smooth(raw_speed(poses, body), kSpeedSmoothingSeconds / poses.frame_time);

  // Local minima (the middle of a flat run), never at the ends.
  std::vector<Cut> cuts;
  for (int f = 1; f + 1 < frames;) {
    int g = f;
    while (g + 1 < frames - 1 && speed[g + 1] == speed[f]) ++g;
    if (speed[f - 1] > speed[f] && speed[g + 1] > speed[g]) cuts.push_back({.frame = (f + g) / 2});
    f = g + 1;
  }
  const int absolute_min_frames =
      std::max(1, static_cast<int>(std::lround(kMinSegmentSeconds / poses.frame_time)));
  for (int f : contact_cuts(poses, body, absolute_min_frames)) {
    auto at = std::lower_bound(cuts.begin(), cuts.end(), f,
                               [](const Cut& c, int frame) { return c.frame < frame; });
    if (at != cuts.end() && at->frame == f)
      at->forced = true;
    else
      cuts.insert(at, Cut{.frame = f, .forced = true});
  }
  const int n = static_cast<int>(cuts.size());
  auto peak_between = [&](int from, int to) {  // max speed over frames [from, to]
    return *std::max_element(speed.begin() + from, speed.begin() + to + 1);
  };
  for (int i = 0; i < n; ++i) {
    cuts[i].prev = i - 1;
    cuts[i].next = i + 1 < n ? i + 1 : -1;
    cuts[i].left_peak = peak_between(i > 0 ? cuts[i - 1].frame : 0, cuts[i].frame);
    cuts[i].right_peak = peak_between(cuts[i].frame, i + 1 < n ? cuts[i + 1].frame : frames - 1);
  }
  auto remove = [&](int i) {
    Cut& cut = cuts[i];
    cut.live = false;
    const double merged = std::max(cut.left_peak, cut.right_peak);
    if (cut.prev >= 0) {
      cuts[cut.prev].next = cut.next;
      cuts[cut.prev].right_peak = merged;
      ++cuts[cut.prev].version;
    }
    if (cut.next >= 0) {
      cuts[cut.next].prev = cut.prev;
      cuts[cut.next].left_peak = merged;
      ++cuts[cut.next].version;
    }
  };

  // 1. Persistence: drop the least significant dip while any is insignificant.
  {
    using Entry = std::tuple<double, int, int>;  // excess, frame order index, version
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
    for (int i = 0; i < n; ++i)
      if (!cuts[i].forced) queue.emplace(dip_excess(cuts[i], speed[cuts[i].frame]), i, 0);
    while (!queue.empty()) {
      const auto [excess, i, version] = queue.top();
      queue.pop();
      if (!cuts[i].live || version != cuts[i].version) continue;
      if (excess >= 0) break;
      const int prev = cuts[i].prev, next = cuts[i].next;
      remove(i);
      for (int k : {prev, next})
        if (k >= 0 && !cuts[k].forced)
          queue.emplace(dip_excess(cuts[k], speed[cuts[k].frame]), k, cuts[k].version);
    }
  }

  // 2. Tempo: median duration between the remaining cuts.
  std::vector<int> lengths;
  {
    int start = 0;
    for (const Cut& cut : cuts) {
      if (!cut.live) continue;
      lengths.push_back(cut.frame - start + 1);
      start = cut.frame + 1;
    }
    lengths.push_back(frames - start);
  }
  std::vector<int> sorted = lengths;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2),
                   sorted.end());
  const double tempo_frames = sorted[sorted.size() / 2];
  const int min_frames = std::max(
      absolute_min_frames, static_cast<int>(std::lround(kMinSegmentTempoFraction * tempo_frames)));

  // 3. Minimum duration: while some segment is too short, take the shortest
  // (earliest on ties) and remove its less significant bounding cut.
  {
    // A segment: (length, start frame, index of the cut ending it; -1 for the last).
    using Segment = std::tuple<int, int, int>;
    int last_live = -1;
    for (int i = 0; i < n; ++i)
      if (cuts[i].live) last_live = i;
    auto segment_of = [&](int i) -> Segment {
      if (i < 0) {
        const int start = last_live >= 0 ? cuts[last_live].frame + 1 : 0;
        return {frames - start, start, -1};
      }
      const int start = cuts[i].prev >= 0 ? cuts[cuts[i].prev].frame + 1 : 0;
      return {cuts[i].frame - start + 1, start, i};
    };
    std::set<Segment> segments;
    for (int i = 0; i < n; ++i)
      if (cuts[i].live) segments.insert(segment_of(i));
    segments.insert(segment_of(-1));
    while (segments.size() > 1 && std::get<0>(*segments.begin()) < min_frames) {
      const int after = std::get<2>(*segments.begin());  // the cut ending it
      const int before = after >= 0 ? cuts[after].prev : last_live;
      auto removable = [&](int k) { return k >= 0 && !cuts[k].forced; };
      int victim = -1;
      if (removable(before) && removable(after)) {
        const double excess_before = dip_excess(cuts[before], speed[cuts[before].frame]);
        const double excess_after = dip_excess(cuts[after], speed[cuts[after].frame]);
        victim = excess_before <= excess_after ? before : after;
      } else if (removable(before)) {
        victim = before;
      } else if (removable(after)) {
        victim = after;
      }
      if (victim < 0) {  // between two contact events: keep it, however short
        segments.erase(segments.begin());
        continue;
      }
      // Replace the segments on both sides of the victim by their union.
      const int prev = cuts[victim].prev, next = cuts[victim].next;
      segments.erase(segment_of(victim));
      segments.erase(segment_of(next));
      remove(victim);
      if (victim == last_live) last_live = prev;
      segments.insert(segment_of(next));
    }
  }

  std::vector<FrameRange> ranges;
  int start = 0;
  for (const Cut& cut : cuts) {
    if (!cut.live) continue;
    ranges.push_back({start, cut.frame});
    start = cut.frame + 1;
  }
  ranges.push_back({start, frames - 1});
  return ranges;
}

}  // namespace dyncomic
