// Planning pages: from a tree and page geometry to a PageLayout (§6.3).
#pragma once

#include <string>

#include "compose/page_layout.h"
#include "tree/snapshot_tree.h"

namespace dyncomic {

struct PlanRequest {
  enum class Mode { kDefault, kPanels, kThreshold, kFit, kTimebar };
  Mode mode = Mode::kDefault;
  int panels = 0;            // kPanels
  double threshold = 0;      // kThreshold
  double timebar_width = 0;  // kTimebar: bar width in points
};

// Lays the requested comic out on pages of `geometry`.
PageLayout plan_pages(const SnapshotTree& tree, const PageGeometry& geometry,
                      const PlanRequest& request);

// The plan as JSON (schema in docs/plan-json.md).
std::string page_layout_json(const PageLayout& layout);

}  // namespace dyncomic
