#include "dyncomic/render/comic_renderer.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>

#include "dyncomic/common/str_cat.h"
#include "dyncomic/render/document_renderer.h"
#include "dyncomic/snapshot/snapshot_builder.h"

namespace dyncomic {
namespace {

constexpr std::string_view kEnDash = "\xE2\x80\x93";

std::string replace_all(std::string text, std::string_view key, std::string_view value) {
  for (std::size_t at = text.find(key); at != std::string::npos;
       at = text.find(key, at + value.size()))
    text.replace(at, key.size(), value);
  return text;
}

std::string file_name_of(const Poses& poses) {
  if (poses.source.empty() || poses.source == "-") return "stdin";
  return std::filesystem::path(poses.source).filename().string();
}

}  // namespace

std::string format_seconds(double seconds, int decimals) {
  char text[48];
  if (seconds < 60) {
    std::snprintf(text, sizeof text, "%.*f", decimals, seconds);
  } else {
    const double rounded =
        std::round(seconds * std::pow(10.0, decimals)) / std::pow(10.0, decimals);
    const int minutes = static_cast<int>(rounded / 60);
    const double rest = rounded - 60.0 * minutes;
    std::snprintf(text, sizeof text, "%d:%0*.*f", minutes, decimals + 3, decimals, rest);
  }
  return text;
}

std::string motion_name(const Poses& poses) {
  if (poses.source.empty() || poses.source == "-") return "motion";
  return std::filesystem::path(poses.source).stem().string();
}

std::string caption_text(const std::string& format, const Poses& poses, FrameRange frames,
                         int panel_number) {
  const int first = poses.first_source_frame + frames.first;
  const int last = poses.first_source_frame + frames.last;
  // A panel covers its frames' time: from its first frame to the end of its
  // last, so consecutive panels' times meet (0.00–1.00, 1.00–2.00).
  const double start = first * poses.frame_time;
  const double end = (last + 1) * poses.frame_time;
  const std::string start_text = format_seconds(start), end_text = format_seconds(end);
  std::string text = replace_all(
      format, "{frames}", str_cat("frames ", std::to_string(first), kEnDash, std::to_string(last)));
  text = replace_all(text, "{first}", std::to_string(first));
  text = replace_all(text, "{last}", std::to_string(last));
  // "1.00–2.00 s", or "1:02.50–1:04.00" once minutes show (no unit needed).
  text = replace_all(text, "{time}", str_cat(start_text, kEnDash, end_text, end < 60 ? " s" : ""));
  text = replace_all(text, "{start}", start_text);
  text = replace_all(text, "{end}", end_text);
  text = replace_all(text, "{duration}",
                     str_cat(format_seconds(end - start), end - start < 60 ? " s" : ""));
  text = replace_all(text, "{panel}", std::to_string(panel_number));
  return replace_all(text, "{motion}", motion_name(poses));
}

ComicDocument make_comic_document(std::span<const ComicSection> sections, const Layout& layout,
                                  const std::string& title) {
  ComicDocument document;
  document.title = title;
  if (document.title.empty() && sections.size() == 1 && sections[0].poses != nullptr)
    document.title = sections[0].name.empty() ? motion_name(*sections[0].poses) : sections[0].name;
  for (const ComicSection& section : sections) {
    const Poses& poses = *section.poses;
    const SnapshotTree& tree = *section.tree;
    const std::string name = section.name.empty() ? motion_name(poses) : section.name;
    if (document.text_origin.empty()) document.text_origin = poses.source;
    const BodyModel& body = *section.body;
    const int first_page = static_cast<int>(document.pages.size());
    const int entry = static_cast<int>(document.outline.size());
    document.outline.push_back({name, first_page, -1});
    int panel_number = 0;
    for (const PageLayoutPage& page : section.plan->pages) {
      DocumentPage out;
      out.motion = name;
      out.file = file_name_of(poses);
      std::optional<FrameRange> span;
      for (const RowLayout& row : page.rows) {
        for (const PanelPlacement& placement : row.panels) {
          const Snapshot& snapshot =
              tree.nodes.at(static_cast<std::size_t>(placement.node)).snapshot;
          out.panels.push_back(
              {placement.panel, placement.caption, make_scene(poses, body, snapshot),
               caption_text(layout.caption, poses, placement.frames, ++panel_number)});
          span = span ? FrameRange{span->first, placement.frames.last} : placement.frames;
        }
      }
      if (section.plan->pages.size() > 1 && span) {
        document.outline.push_back(
            {str_cat("page ", std::to_string(document.pages.size() + 1), ": frames ",
                     std::to_string(poses.first_source_frame + span->first), kEnDash,
                     std::to_string(poses.first_source_frame + span->last)),
             static_cast<int>(document.pages.size()), entry});
      }
      document.pages.push_back(std::move(out));
    }
  }
  return document;
}

std::string render_comics(std::span<const ComicSection> sections, const Layout& layout,
                          const ComicTemplate& look, const std::string& title,
                          const RenderOptions& options) {
  return render_document(make_comic_document(sections, layout, title), layout, look, options);
}

std::string render_comic(const Poses& poses, const BodyModel& body, const SnapshotTree& tree,
                         const PageLayout& plan, const Layout& layout, const ComicTemplate& look,
                         const std::string& title, const RenderOptions& options) {
  const ComicSection section{&poses, &body, &tree, &plan, ""};
  return render_comics(std::span(&section, 1), layout, look, title, options);
}

}  // namespace dyncomic
