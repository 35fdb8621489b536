// Scenes and documents made up for the render tests: a walking stick figure
// drawn the way snapshot/ projects one (Scene2D), without the pipeline.
#pragma once

#include <string>

#include "dyncomic/compose/page_layout.h"
#include "dyncomic/document/comic_document.h"
#include "dyncomic/document/comic_pages.h"
#include "dyncomic/layout/layout.h"
#include "dyncomic/snapshot/scene2d.h"

namespace dyncomic::testing {

// A figure 1.7 units tall walking `distance` units to the right over
// `frames` frames, with `poses` key poses spread over the walk, the two
// trajectories of its right hand and left foot, and a ground line at y = 0.
// `turn` in [0, 1] bends the path upward (a view of a turning walk).
Scene2D walking_scene(int frames = 120, int poses = 3, double distance = 2.0, double turn = 0.0);

// A scene seen from above: a spiral path, small figures, no ground.
Scene2D top_view_scene(int frames = 240);

// A page layout on `layout`'s geometry: `panels` panels filling rows of
// natural widths from the scene aspect, as the planner would, spilling onto
// pages. Frames are 120 per panel.
PageLayout synthetic_plan(const Layout& layout, int panels);

// The document for `plan` on `layout`'s pages (document_on_layout): each
// panel gets walking_scene() and a caption "frames A–B" / "0.00–1.00 s".
ComicDocument synthetic_document(const Layout& layout, const PageLayout& plan,
                                 const std::string& title);

}  // namespace dyncomic::testing
