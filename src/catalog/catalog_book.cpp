#include "dyncomic/catalog/catalog_book.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <optional>

#include <nlohmann/json.hpp>

#include "dyncomic/common/ascii.h"
#include "dyncomic/common/error.h"
#include "dyncomic/common/str_cat.h"
#include "dyncomic/document/captions.h"
#include "dyncomic/document/comic_pages.h"

namespace dyncomic {

namespace {

// What a column means for an entry: the value --sort and --group-by compare.
std::optional<std::string> column_value(const CatalogEntry& entry, const std::string& column) {
  const std::string name = ascii_lower(column);
  if (name == "name") return entry.name;
  if (name == "title") return entry.display_title();
  if (name == "folder") return entry.folder;
  if (name == "description") return entry.description;
  if (name == "tags") return entry.tags;
  if (name == "path") return entry.path;
  for (const auto& [header, value] : entry.columns)
    if (ascii_lower(header) == name) return value;
  return std::nullopt;
}

void check_column(std::span<const CatalogEntry> entries, const std::string& field,
                  const std::string& column) {
  if (column.empty() || (ascii_lower(column) == "duration" && field == "sort")) return;
  if (entries.empty()) return;
  for (const CatalogEntry& entry : entries)
    if (column_value(entry, column)) return;
  std::string known = "name, title, folder, path, description, tags";
  for (const auto& [header, value] : entries.front().columns) known += ", " + header;
  throw RequestError(field, column, str_cat("no such column; the motions have ", known));
}

// The caption band of a motion: its description, tags and further columns.
std::string description_text(const CatalogEntry& entry) {
  std::vector<std::string> parts;
  if (!entry.description.empty()) parts.push_back(entry.description);
  if (!entry.tags.empty()) parts.push_back("tags: " + entry.tags);
  for (const auto& [header, value] : entry.columns)
    if (!value.empty()) parts.push_back(header + ": " + value);
  std::string text;
  for (const std::string& part : parts) text += (text.empty() ? "" : "  ·  ") + part;
  return text;
}

std::string motion_facts(const CatalogMotion& motion) {
  return str_cat(format_seconds(motion.duration()), " s  ·  ", std::to_string(motion.frame_count),
                 motion.frame_count == 1 ? " frame" : " frames");
}

PlacedText text_at(std::string text, Rect box, FontRole font, TextAlign align,
                   const TextOrigin& origin) {
  return PlacedText{std::move(text), box, font, align, VerticalAlign::kMiddle, origin};
}

}  // namespace

void check_catalog_book_options(std::span<const CatalogEntry> entries,
                                const CatalogBookOptions& options) {
  check_column(entries, "group_by", options.group_by);
  check_column(entries, "sort", options.sort == "name" ? "" : options.sort);
}

CatalogBook make_catalog_book(std::span<const CatalogMotion> motions,
                              std::span<const CatalogFailure> failures, const Layout& layout,
                              const CatalogBookOptions& options) {
  std::vector<CatalogEntry> entries;
  for (const CatalogMotion& motion : motions) entries.push_back(motion.entry);
  check_catalog_book_options(entries, options);
  const PageGeometry& g = layout.geometry;
  const double x0 = g.margin_left, width = g.content_width();
  const double top = g.margin_top + g.header_height;
  const double bottom = g.height - g.margin_bottom - g.footer_height;
  const int rows = std::max(1, options.rows_per_motion);
  const double rows_height = rows * g.panel_height + (rows - 1) * g.row_gutter;
  const double block = kMotionHeadingHeight + rows_height + g.caption_height;
  const std::string title = options.title.empty() ? kDefaultCatalogTitle : options.title;
  const TextOrigin title_origin = TextOrigin::field("title");

  // Sections and the order inside them.
  std::vector<int> order(motions.size());
  std::iota(order.begin(), order.end(), 0);
  const auto key = [&](int m) -> std::string {
    const CatalogEntry& e = motions[static_cast<std::size_t>(m)].entry;
    if (options.sort.empty() || options.sort == "name") return e.display_title();
    return column_value(e, options.sort).value_or("");
  };
  const auto group = [&](int m) -> std::string {
    if (options.group_by.empty()) return "";
    return column_value(motions[static_cast<std::size_t>(m)].entry, options.group_by).value_or("");
  };
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    const std::string ga = group(a), gb = group(b);
    if (ga != gb) return natural_less(ga, gb);
    if (ascii_lower(options.sort) == "duration") {
      const double da = motions[static_cast<std::size_t>(a)].duration();
      const double db = motions[static_cast<std::size_t>(b)].duration();
      if (da != db) return da < db;
      return false;
    }
    const std::string ka = key(a), kb = key(b);
    if (ka != kb) return natural_less(ka, kb);
    return false;
  });

  CatalogBook book;
  // Place the motions on pages counted from the first page after the index.
  struct Placed {
    std::vector<PanelContent> panels;
    std::vector<PlacedText> texts;
    std::vector<PlacedDrawing> drawings;
  };
  std::vector<Placed> pages(1);
  double y = top;
  std::optional<std::string> current_group;
  const auto new_page = [&] {
    pages.emplace_back();
    y = top;
  };
  for (int m : order) {
    const CatalogMotion& motion = motions[static_cast<std::size_t>(m)];
    const TextOrigin origin = TextOrigin::file(motion.entry.where.file);
    if (!options.group_by.empty() && (!current_group || *current_group != group(m))) {
      current_group = group(m);
      const std::string heading =
          current_group->empty()
              ? (ascii_lower(options.group_by) == "folder" ? std::string("(no folder)")
                                                           : str_cat("(no ", options.group_by, ")"))
              : *current_group;
      book.sections.push_back(heading);
      if (y > top && y + kSectionHeadingHeight + block > bottom) new_page();
      pages.back().texts.push_back(text_at(heading, {x0, y, width, kSectionHeadingHeight},
                                           FontRole::kHeading, TextAlign::kLeft, origin));
      y += kSectionHeadingHeight;
    }
    if (y > top && y + block > bottom) new_page();
    book.placements.push_back(
        {m, static_cast<int>(pages.size()) - 1, static_cast<int>(book.sections.size()) - 1, y});
    Placed& page = pages.back();
    page.texts.push_back(text_at(motion.entry.display_title(),
                                 {x0, y, width * 0.7, kMotionHeadingHeight}, FontRole::kHeading,
                                 TextAlign::kLeft, origin));
    page.texts.push_back(text_at(motion_facts(motion),
                                 {x0 + width * 0.7, y, width * 0.3, kMotionHeadingHeight},
                                 FontRole::kCaption, TextAlign::kRight, origin));
    const double rows_top = y + kMotionHeadingHeight;
    // The plan's rows stand from the top margin of their own page.
    const auto on_page = [&](Rect rect) {
      rect.y = rows_top + (rect.y - g.margin_top);
      return rect;
    };
    if (!motion.rows_pdf.empty()) {
      const Rect box = rows_drawing_box(motion_rows_geometry(g, rows));
      page.drawings.push_back({on_page(box), motion.rows_pdf});
    } else {
      std::size_t scene = 0;
      for (const PageLayoutPage& plan_page : motion.plan.pages)
        for (const RowLayout& row : plan_page.rows)
          for (const PanelPlacement& panel : row.panels)
            page.panels.push_back({on_page(panel.panel), motion.scenes[scene++], std::nullopt});
    }
    const std::string description = description_text(motion.entry);
    if (g.caption_height > 0 && !description.empty())
      page.texts.push_back(text_at(description,
                                   {x0, rows_top + rows_height, width, g.caption_height},
                                   FontRole::kCaption, TextAlign::kLeft, origin));
    y += block + g.row_gutter;
  }
  if (motions.empty()) pages.clear();
  // The "not included" pages.
  int not_included_page = -1;
  if (!failures.empty()) {
    new_page();
    if (motions.empty()) pages.erase(pages.begin(), pages.end() - 1);
    not_included_page = static_cast<int>(pages.size()) - 1;
    pages.back().texts.push_back(text_at("Not included", {x0, y, width, kSectionHeadingHeight},
                                         FontRole::kHeading, TextAlign::kLeft, title_origin));
    y += kSectionHeadingHeight;
    for (const CatalogFailure& failure : failures) {
      if (y + kIndexLineHeight > bottom) new_page();
      pages.back().texts.push_back(text_at(failure.message, {x0, y, width, kIndexLineHeight},
                                           FontRole::kCaption, TextAlign::kLeft,
                                           TextOrigin::file(failure.entry.path)));
      y += kIndexLineHeight;
    }
  }

  // The index: a line per section and per motion, and one for "not included".
  struct IndexLine {
    std::string text;
    int page = 0;  // 0-based, among the pages after the index
    bool section = false;
    TextOrigin origin;
  };
  std::vector<IndexLine> lines;
  int last_section = -1;
  for (const CatalogPlacement& placed : book.placements) {
    if (placed.section != last_section) {
      last_section = placed.section;
      lines.push_back({book.sections[static_cast<std::size_t>(placed.section)], placed.page, true,
                       title_origin});
    }
    const CatalogMotion& motion = motions[static_cast<std::size_t>(placed.motion)];
    lines.push_back({motion.entry.display_title(), placed.page, false,
                     TextOrigin::file(motion.entry.where.file)});
  }
  if (not_included_page >= 0)
    lines.push_back({str_cat("Not included (", std::to_string(failures.size()), ")"),
                     not_included_page, true, title_origin});
  const int first_lines =
      std::max(1, static_cast<int>((bottom - top - kSectionHeadingHeight) / kIndexLineHeight));
  const int later_lines = std::max(1, static_cast<int>((bottom - top) / kIndexLineHeight));
  const int line_count = static_cast<int>(lines.size());
  book.index_pages =
      1 +
      (line_count > first_lines ? (line_count - first_lines + later_lines - 1) / later_lines : 0);
  std::vector<Placed> index(static_cast<std::size_t>(book.index_pages));
  {
    int page = 0;
    double line_y = top;
    index[0].texts.push_back(text_at("Index", {x0, line_y, width, kSectionHeadingHeight},
                                     FontRole::kHeading, TextAlign::kLeft, title_origin));
    line_y += kSectionHeadingHeight;
    for (const IndexLine& line : lines) {
      if (line_y + kIndexLineHeight > bottom + 1e-9) {
        ++page;
        line_y = top;
      }
      const double indent = line.section || options.group_by.empty() ? 0 : kIndexLineHeight;
      const FontRole font = line.section ? FontRole::kHeading : FontRole::kCaption;
      auto& texts = index[static_cast<std::size_t>(page)].texts;
      texts.push_back(text_at(line.text,
                              {x0 + indent, line_y, width * 0.8 - indent, kIndexLineHeight}, font,
                              TextAlign::kLeft, line.origin));
      texts.push_back(text_at(std::to_string(book.index_pages + line.page + 1),
                              {x0 + width * 0.8, line_y, width * 0.2, kIndexLineHeight}, font,
                              TextAlign::kRight, title_origin));
      line_y += kIndexLineHeight;
    }
  }
  for (CatalogPlacement& placed : book.placements) placed.page += book.index_pages;
  if (not_included_page >= 0) not_included_page += book.index_pages;

  std::vector<Placed> all = std::move(index);
  std::move(pages.begin(), pages.end(), std::back_inserter(all));
  std::vector<PanelPage> panel_pages;
  for (Placed& page : all) {
    PanelPage out;
    out.panels = std::move(page.panels);
    out.motion = title;
    out.file = "";
    out.motion_origin = title_origin;
    panel_pages.push_back(std::move(out));
  }
  book.document = document_on_layout(std::move(panel_pages), layout, title);
  for (std::size_t p = 0; p < all.size(); ++p) {
    book.document.pages[p].texts = std::move(all[p].texts);
    book.document.pages[p].drawings = std::move(all[p].drawings);
  }

  // The outline: the index, each section with its motions, "not included".
  std::vector<OutlineEntry>& outline = book.document.outline;
  outline.push_back({"Index", 0, -1});
  int section_entry = -1;
  last_section = -1;
  for (const CatalogPlacement& placed : book.placements) {
    if (placed.section != last_section) {
      last_section = placed.section;
      section_entry = static_cast<int>(outline.size());
      outline.push_back({book.sections[static_cast<std::size_t>(placed.section)], placed.page, -1});
    }
    outline.push_back({motions[static_cast<std::size_t>(placed.motion)].entry.display_title(),
                       placed.page, placed.section >= 0 ? section_entry : -1});
  }
  if (not_included_page >= 0) outline.push_back({"Not included", not_included_page, -1});
  return book;
}

std::string catalog_plan_json(const CatalogBook& book, std::span<const CatalogMotion> motions,
                              std::span<const CatalogFailure> failures) {
  using Json = nlohmann::ordered_json;
  Json out;
  out["page"] = {{"width", book.document.width}, {"height", book.document.height}};
  out["pages"] = book.document.pages.size();
  out["index_pages"] = book.index_pages;
  out["sections"] = book.sections;
  Json list = Json::array();
  for (const CatalogPlacement& placed : book.placements) {
    const CatalogMotion& motion = motions[static_cast<std::size_t>(placed.motion)];
    Json m;
    m["path"] = motion.entry.path;
    m["title"] = motion.entry.display_title();
    m["frame_count"] = motion.frame_count;
    m["frame_time"] = motion.frame_time;
    m["page"] = placed.page + 1;
    m["section"] = placed.section >= 0
                       ? Json(book.sections[static_cast<std::size_t>(placed.section)])
                       : Json(nullptr);
    Json panels = Json::array();
    for (const PageLayoutPage& page : motion.plan.pages)
      for (const RowLayout& row : page.rows)
        for (const PanelPlacement& panel : row.panels)
          panels.push_back(
              {{"node", panel.node}, {"first", panel.frames.first}, {"last", panel.frames.last}});
    m["rows"] = motion.plan.pages.empty() ? 0 : motion.plan.pages.front().rows.size();
    m["panels"] = std::move(panels);
    list.push_back(std::move(m));
  }
  out["motions"] = std::move(list);
  Json skipped = Json::array();
  for (const CatalogFailure& failure : failures)
    skipped.push_back({{"path", failure.entry.path}, {"message", failure.message}});
  out["not_included"] = std::move(skipped);
  return out.dump(1) + "\n";
}

}  // namespace dyncomic
