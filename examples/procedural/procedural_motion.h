// Procedurally animated figures written as BVH: the motions the project ships
// in examples/ and uses in tests where a known answer is needed.
#pragma once

#include <string>

namespace dyncomic::examples {

// The path the figure's root walks along, on the floor.
enum class WalkPath { kStraight, kCircle, kSpiral, kStandStill };

struct ProceduralMotionSpec {
  WalkPath path = WalkPath::kStraight;
  double walk_seconds = 4.0;    // walking part
  double action_seconds = 0.0;  // afterwards: the figure stops and waves / jumps
  double frame_rate = 60.0;
  double radius = 2.0;  // metres, for circle and spiral paths
};

// A complete BVH file (y-up, centimetres, one subject). Deterministic.
std::string procedural_bvh(const ProceduralMotionSpec& spec);

}  // namespace dyncomic::examples
