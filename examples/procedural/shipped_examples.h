// The motions shipped in examples/, by file name and recipe.
#pragma once

#include <vector>

#include "procedural/procedural_motion.h"

namespace dyncomic::examples {

struct ShippedExample {
  const char* file_name;
  ProceduralMotionSpec spec;
};

// walk_and_wave.bvh: walks a quarter-and-more circle (8 s), then waves and hops (5 s).
// The demo (`dyncomic demo`) and the README's quick start use it.
inline std::vector<ShippedExample> shipped_examples() {
  return {
      {"walk_and_wave.bvh", {WalkPath::kCircle, 8.0, 5.0, 60.0, 4.0}},
  };
}

}  // namespace dyncomic::examples
