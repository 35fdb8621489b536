// The explorer page: one self-contained HTML file in which a motion's
// snapshot tree is explored as a *dynamic* comic (§6): lengthened and
// shortened by combining complexity (§6.1), expanded and collapsed node by
// node, browsed over a time bar with a playhead (§6.2), its rows re-wrapped
// to the window (§6.3), and sent back to print as the `comic --cut` command
// of what is on screen. docs/explorer.md describes the page and its script
// API. The page needs no network: its script, style and data are inside.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "dyncomic/compose/cut.h"
#include "dyncomic/explore/page_data.h"
#include "dyncomic/layout/comic_template.h"
#include "dyncomic/motion/poses.h"
#include "dyncomic/snapshot/body_model.h"
#include "dyncomic/tree/snapshot_tree.h"

namespace dyncomic {

struct ExplorerRequest {
  std::string title;  // the page's heading and <title>; any text (it is escaped)
  // The command that prints a comic of this tree, without its --cut and -o
  // ("dyncomic comic walk.bvh --frames 0:500"): the page appends the cut it
  // shows and "-o NAME.pdf".
  std::string print_command;
  std::string output_name = "comic";  // NAME of the printed -o NAME.pdf and the plan file
  Cut first_view;                     // the comic shown on load (a cut of the tree)
};

// The figure is animated at no more than this many frames a second: the
// page embeds every joint's position at every `play_stride` frame only
// (smooth to the eye, and a 120 fps capture's page a quarter the size).
inline constexpr double kMaxPlayRate = 30.0;

// Every how many frames of a motion of `frame_time` seconds the page keeps
// the figure's positions for play: the least stride at or under kMaxPlayRate.
int play_stride(double frame_time);

// The data the page embeds (docs/explorer.md, "The embedded data"): the tree
// (per node its frames, children, complexity, view, aspect, scene and the
// projection of its view), the order of §6.1's expansions, the first view,
// the look of `look` and the positions of the drawn joints for play, all
// coordinates whole numbers of picture units.
nlohmann::ordered_json explorer_data(const SnapshotTree& tree, const Poses& poses,
                                     const BodyModel& body, const ComicTemplate& look,
                                     const ExplorerRequest& request);

// The whole page: the HTML template of src/explore/page/ with its style,
// script (the pages' shared drawing, then the explorer's) and explorer_data
// in it.
std::string explorer_html(const SnapshotTree& tree, const Poses& poses, const BodyModel& body,
                          const ComicTemplate& look, const ExplorerRequest& request);

}  // namespace dyncomic
