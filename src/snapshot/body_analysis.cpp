#include "dyncomic/snapshot/body_analysis.h"

#include "dyncomic/motion/normalize.h"

namespace dyncomic {

BodyAnalysis analyze_body(const Poses& poses) {
  require_normalized(poses);
  BodyAnalysis analysis;
  analysis.body = make_body_model(poses);
  analysis.clouds = make_pose_clouds(poses, analysis.body);
  return analysis;
}

}  // namespace dyncomic
