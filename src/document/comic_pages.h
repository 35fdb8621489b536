// Comic pages: a motion's page plan made into a document (§6.3's pages).
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "dyncomic/compose/page_layout.h"
#include "dyncomic/document/comic_document.h"
#include "dyncomic/document/timecode.h"
#include "dyncomic/layout/layout.h"
#include "dyncomic/motion/poses.h"
#include "dyncomic/notes/cues.h"
#include "dyncomic/snapshot/body_model.h"
#include "dyncomic/tree/snapshot_tree.h"

namespace dyncomic {

// One motion of a document (a contact sheet holds several), borrowed: its
// poses, body model (BodyAnalysis::body), snapshot tree and the page plan
// made from that tree (plan_pages on the layout's geometry).
struct ComicSection {
  const Poses* poses = nullptr;
  const BodyModel* body = nullptr;
  const SnapshotTree* tree = nullptr;
  const PageLayout* plan = nullptr;
  std::string name;  // its outline entry and {motion}; empty: motion_name(poses)
  // Every page shows a floor map in the layout's place for one
  // (shows_floor_map; the plan made on geometry_with_floor_map).
  bool floor_map = false;
  // {timecode}'s clock; none: the motion's rate rounded to a standard
  // timecode rate, from 00:00:00:00 (default_timecode_clock).
  std::optional<TimecodeClock> timecode{};
  // {note}: under each panel the texts of the cues overlapping its frames
  // (cue times in seconds from the file's first frame); none: no notes.
  const CueTrack* notes = nullptr;
};

// The pages of `sections` on `layout`'s paper, each motion from a new page:
// every panel shows make_scene() of its node's snapshot and a caption from
// layout.caption (frames as numbered in the file, times from the file's
// start, caption_text); headers and footers with their placeholders
// replaced. `title` is the PDF title and {title}; empty means the motion's
// name when there is one motion. The outline has an entry per section and,
// for a section of several pages, one per page. A section with floor_map
// has one on each of its pages, at the right end of the header band (whose
// text keeps the band's own height and gives the map its width).
ComicDocument make_comic_document(std::span<const ComicSection> sections, const Layout& layout,
                                  const std::string& title);

// Space between a panel and its caption's first line, points.
inline constexpr double kCaptionGap = 1.5;

// Pages whose panels are made already (by make_comic_document, or by a
// program with pictures of its own), before their bands are filled in.
struct PanelPage {
  std::vector<PanelContent> panels;
  std::string motion;        // {motion}
  std::string file;          // {file}
  TextOrigin motion_origin;  // what {motion} and {file} came from (the motion file)
};

// A document of `pages` on `layout`'s paper: page size and bleed, and the
// header and footer of every page with {title} (`title`, the request field
// "title"), {motion}, {file}, {page} and {pages} replaced. No outline.
ComicDocument document_on_layout(std::vector<PanelPage> pages, const Layout& layout,
                                 const std::string& title);

}  // namespace dyncomic
