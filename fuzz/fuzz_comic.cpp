// End to end: a small fuzzed BVH → poses → body analysis → snapshot tree →
// page plan → comic document → one SVG rendered in memory. Inputs are cut
// to a few hundred frames and joints so that each run stays short; what the
// target looks for is a motion the readers accept that a later stage
// cannot take (an assert, a NaN reaching the planner, a page overflow).
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "dyncomic/compose/page_planner.h"
#include "dyncomic/document/comic_pages.h"
#include "dyncomic/layout/resources.h"
#include "dyncomic/motion/bvh_reader.h"
#include "dyncomic/motion/forward_kinematics.h"
#include "dyncomic/motion/normalize.h"
#include "dyncomic/render/document_renderer.h"
#include "dyncomic/snapshot/body_analysis.h"
#include "dyncomic/tree/tree_builder.h"

#include "fuzz_support.h"

namespace {
// Bounds that keep one run well under a second under the sanitizers.
constexpr std::size_t kMaxInputBytes = 64 * 1024;
constexpr int kMaxFrames = 400;
constexpr int kMaxJoints = 96;
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > kMaxInputBytes) return 0;
  using namespace dyncomic;
  static const DataDirs dirs{DYNCOMIC_FUZZ_DATA};
  static const Layout layout = load_layout("a4-storyboard", dirs);
  static const ComicTemplate look = load_template("classic", dirs);
  fuzz::expect_only_library_errors([&] {
    const Motion motion = read_bvh(fuzz::as_text(data, size), "fuzz.bvh");
    if (motion.frame_count < 1 || motion.frame_count > kMaxFrames ||
        motion.skeleton.joints.size() > kMaxJoints)
      return;
    const Poses poses = normalize_poses(compute_world_positions(motion));
    const BodyAnalysis body = analyze_body(poses);
    const SnapshotTree tree = build_snapshot_tree(poses, body);
    const PageLayout plan = plan_pages(tree, layout.geometry, PlanRequest{});
    const ComicSection section{&poses, &body.body, &tree, &plan, "fuzz"};
    const ComicDocument document = make_comic_document(std::span(&section, 1), layout, "");
    RenderOptions options;
    options.format = OutputFormat::kSvg;
    (void)render_document(document, look, options);
  });
  return 0;
}
