// The publishing entry point: from a motion's poses, its snapshot tree and a
// page plan to the bytes of a PDF, SVG or PNG comic (DESIGN §3.6, issue 5).
#pragma once

#include <span>
#include <string>
#include <vector>

#include "dyncomic/compose/page_layout.h"
#include "dyncomic/layout/comic_template.h"
#include "dyncomic/layout/layout.h"
#include "dyncomic/motion/poses.h"
#include "dyncomic/render/comic_document.h"
#include "dyncomic/render/output_format.h"
#include "dyncomic/snapshot/body_model.h"
#include "dyncomic/tree/snapshot_tree.h"

namespace dyncomic {

// The comic of one motion laid out by `plan` (compose/plan_pages on
// `layout.geometry`), on `layout`'s paper in `look`, as the bytes of a file
// of `options.format` (output_format_for_path picks it from a file name).
// `title` is the PDF title and the header's {title}; empty means the
// motion's name. Each panel shows make_scene() of its node's snapshot and
// a caption from layout.caption (frames as numbered in the file, times from
// the file's start). Deterministic. Throws InputError for text no installed
// font can draw or an unreadable background sheet.
std::string render_comic(const Poses& poses, const BodyModel& body, const SnapshotTree& tree,
                         const PageLayout& plan, const Layout& layout, const ComicTemplate& look,
                         const std::string& title, const RenderOptions& options);

// One motion of a document with several (a contact sheet): its pages follow
// the previous motion's, and it gets its own outline entry.
struct ComicSection {
  const Poses* poses = nullptr;
  const BodyModel* body = nullptr;  // make_body_model(*poses)
  const SnapshotTree* tree = nullptr;
  const PageLayout* plan = nullptr;
  std::string name;  // outline entry and {motion}; empty: the motion's name
};

// The document render_comic draws (exposed for tests): pages, panels with
// their scenes and captions, outline (one entry per section, one child per
// page of a section with several).
ComicDocument make_comic_document(std::span<const ComicSection> sections, const Layout& layout,
                                  const std::string& title);

// Several motions in one file, each from a new page.
std::string render_comics(std::span<const ComicSection> sections, const Layout& layout,
                          const ComicTemplate& look, const std::string& title,
                          const RenderOptions& options);

// A motion's name for captions and titles: its file name without folder and
// extension ("131_03" for ".../131_03.bvh"); "motion" for standard input.
std::string motion_name(const Poses& poses);

// `format` with the placeholders of one panel replaced: {frames} "frames A–B",
// {first}, {last} (frames as numbered in the file), {time} "S–E s" (or
// "m:ss.ss–m:ss.ss" once the end is a minute or more), {start}, {end}
// (seconds from the file's start, the end being that of the panel's last
// frame), {duration}, {panel} (1-based), {motion}.
std::string caption_text(const std::string& format, const Poses& poses, FrameRange frames,
                         int panel_number);

// The seconds `seconds` as captions write them: "12.50" below a minute,
// "1:02.50" from one on, with `decimals` decimals.
std::string format_seconds(double seconds, int decimals = 2);

}  // namespace dyncomic
