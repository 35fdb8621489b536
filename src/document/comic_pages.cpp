#include "dyncomic/document/comic_pages.h"

#include <optional>

#include "dyncomic/common/str_cat.h"
#include "dyncomic/document/captions.h"
#include "dyncomic/document/floor_map.h"
#include "dyncomic/snapshot/snapshot_builder.h"

namespace dyncomic {
namespace {

constexpr std::string_view kEnDash = "\xE2\x80\x93";
constexpr const char* kComicSubject = "Dynamic comic (Choi et al. 2013)";

// A band of `format` in `area`: each part names where its text came from,
// the request's title, the motion file, or else the layout itself.
DocumentBand make_band(const DocumentBand& format, const PageText& values, const TextOrigin& motion,
                       const Layout& layout) {
  DocumentBand band = format;
  for (std::size_t k = 0; k < band.parts.size(); ++k) {
    const std::string& source = format.parts[k];
    band.origins[k] =
        source.find("{title}") != std::string::npos ? TextOrigin::field("title")
        : source.find("{motion}") != std::string::npos || source.find("{file}") != std::string::npos
            ? motion
            : TextOrigin::file(layout.source);
    band.parts[k] = page_band_text(source, values);
  }
  return band;
}

// Crop marks: two at each corner of the trim box, on its edges' lines,
// from kCropMarkOffset beyond the bleed outwards (outside the BleedBox, so
// trimming never leaves a mark on the page).
std::vector<ComicDocument::Line> crop_marks(const ComicDocument& document) {
  const Rect trim = document.trim_box();
  const double near = document.mark_space - kCropMarkOffset;  // from the media edge
  const double far = near - kCropMarkLength;
  std::vector<ComicDocument::Line> marks;
  for (const double x : {trim.x, trim.x + trim.w}) {
    marks.push_back({x, far, x, near});
    marks.push_back({x, document.height - near, x, document.height - far});
  }
  for (const double y : {trim.y, trim.y + trim.h}) {
    marks.push_back({far, y, near, y});
    marks.push_back({document.width - near, y, document.width - far, y});
  }
  return marks;
}

}  // namespace

ComicDocument document_on_layout(std::vector<PanelPage> pages, const Layout& layout,
                                 const std::string& title) {
  const PageGeometry& g = layout.geometry;
  ComicDocument document;
  document.title = title;
  document.subject = kComicSubject;
  document.width = layout.media_width();
  document.height = layout.media_height();
  document.bleed = layout.bleed;
  document.mark_space = layout.mark_space();
  if (layout.crop_marks) document.crop_marks = crop_marks(document);
  DocumentBand header, footer;
  header.area = {g.margin_left, g.margin_top, g.content_width(), g.header_height};
  header.font = FontRole::kHeader;
  header.parts = {layout.header.left, layout.header.center, layout.header.right};
  footer.area = {g.margin_left, g.height - g.margin_bottom - g.footer_height, g.content_width(),
                 g.footer_height};
  footer.font = FontRole::kFooter;
  footer.parts = {layout.footer.left, layout.footer.center, layout.footer.right};
  const int count = static_cast<int>(pages.size());
  for (int p = 0; p < count; ++p) {
    PanelPage& page = pages[static_cast<std::size_t>(p)];
    const PageText values{title, page.motion, page.file, p + 1, count};
    DocumentPage out;
    out.header = make_band(header, values, page.motion_origin, layout);
    out.footer = make_band(footer, values, page.motion_origin, layout);
    out.panels = std::move(page.panels);
    document.pages.push_back(std::move(out));
  }
  return document;
}

ComicDocument make_comic_document(std::span<const ComicSection> sections, const Layout& layout,
                                  const std::string& title) {
  std::string document_title = title;
  if (document_title.empty() && sections.size() == 1 && sections[0].poses != nullptr)
    document_title = sections[0].name.empty() ? motion_name(*sections[0].poses) : sections[0].name;
  std::vector<PanelPage> pages;
  std::vector<OutlineEntry> outline;
  std::vector<std::optional<FloorMap>> maps;  // per page
  const PageGeometry& g = layout.geometry;
  const Rect map_box{g.margin_left + g.content_width() - layout.floor_map.width, g.margin_top,
                     layout.floor_map.width, layout.floor_map.height};
  for (const ComicSection& section : sections) {
    const Poses& poses = *section.poses;
    const SnapshotTree& tree = *section.tree;
    const std::string name = section.name.empty() ? motion_name(poses) : section.name;
    const TextOrigin motion = TextOrigin::file(poses.source);
    const int entry = static_cast<int>(outline.size());
    outline.push_back({name, static_cast<int>(pages.size()), -1});
    int panel_number = 0;
    const bool with_map =
        section.floor_map && layout.floor_map.position == FloorMapPlace::Position::kHeader;
    const std::vector<FloorPath> paths =
        with_map ? subject_floor_paths(poses, *section.body, tree.nodes[tree.root].snapshot)
                 : std::vector<FloorPath>{};
    for (const PageLayoutPage& page : section.plan->pages) {
      std::vector<NumberedPanel> numbered;
      PanelPage out;
      out.motion = name;
      out.file = motion_file_name(poses);
      out.motion_origin = motion;
      std::optional<FrameRange> span;
      for (const RowLayout& row : page.rows) {
        for (const PanelPlacement& placement : row.panels) {
          const Snapshot& snapshot =
              tree.nodes.at(static_cast<std::size_t>(placement.node)).snapshot;
          PanelContent panel{placement.panel, make_scene(poses, *section.body, snapshot), {}};
          // The plan numbers the panels (a choice of panels keeps the comic's numbers).
          panel_number = placement.number > 0 ? placement.number : panel_number + 1;
          CaptionExtras extras;
          if (section.timecode) extras.timecode = &*section.timecode;
          if (section.notes != nullptr) {
            const double start =
                (poses.first_source_frame + placement.frames.first) * poses.frame_time;
            const double end =
                (poses.first_source_frame + placement.frames.last + 1) * poses.frame_time;
            extras.note = cue_text_between(*section.notes, start, end);
          }
          const std::string caption =
              caption_text(layout.caption, poses, placement.frames, panel_number, extras);
          const Rect box{placement.caption.x, placement.caption.y + kCaptionGap,
                         placement.caption.w, placement.caption.h - kCaptionGap};
          if (!caption.empty() && box.h > 0)
            panel.caption =
                PlacedText{caption,
                           box,
                           FontRole::kCaption,
                           std::nullopt,
                           VerticalAlign::kTop,
                           extras.note.empty() ? motion : TextOrigin::file(section.notes->source),
                           !extras.note.empty()};
          out.panels.push_back(std::move(panel));
          numbered.push_back({placement.frames, panel_number});
          span = span ? FrameRange{span->first, placement.frames.last} : placement.frames;
        }
      }
      if (section.plan->pages.size() > 1 && span) {
        outline.push_back({str_cat("page ", std::to_string(pages.size() + 1), ": frames ",
                                   std::to_string(poses.first_source_frame + span->first), kEnDash,
                                   std::to_string(poses.first_source_frame + span->last)),
                           static_cast<int>(pages.size()), entry});
      }
      pages.push_back(std::move(out));
      maps.push_back(with_map ? std::optional(make_floor_map(paths, numbered, map_box, motion))
                              : std::nullopt);
    }
  }
  ComicDocument document = document_on_layout(std::move(pages), layout, document_title);
  for (std::size_t p = 0; p < maps.size(); ++p) {
    if (!maps[p]) continue;
    DocumentPage& page = document.pages[p];
    page.header.area.w = std::max(0.0, page.header.area.w - map_box.w - kFloorMapGap);
    page.floor_map = std::move(maps[p]);
  }
  document.outline = std::move(outline);
  return document;
}

}  // namespace dyncomic
