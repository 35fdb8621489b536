// The motion the project ships (examples/walk_and_wave.bvh) read, analysed
// and made into its snapshot tree once per test program, for the tests of
// the stages that start from a tree (document/, render/).
#pragma once

#include "dyncomic/compose/page_planner.h"
#include "dyncomic/snapshot/body_analysis.h"
#include "dyncomic/tree/tree_builder.h"

#include "support/motion_files.h"
#include "support/shared_data.h"

namespace dyncomic::testing {

struct ExampleTree {
  Poses poses;
  BodyAnalysis body;
  SnapshotTree tree;
};

inline const ExampleTree& example_tree() {
  static const ExampleTree example = [] {
    ExampleTree e;
    e.poses = load_poses(example_motion());
    e.body = analyze_body(e.poses);
    e.tree = build_snapshot_tree(e.poses, e.body);
    return e;
  }();
  return example;
}

// The request for the longest comic of `tree`: every leaf a panel.
inline PlanRequest every_leaf(const SnapshotTree& tree) {
  PlanRequest request;
  request.mode = PlanRequest::Mode::kPanels;
  request.panels = tree.leaf_count();
  return request;
}

}  // namespace dyncomic::testing
