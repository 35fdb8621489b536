#include "dyncomic/layout/layout.h"

#include <algorithm>
#include <filesystem>
#include <optional>

#include "dyncomic/common/str_cat.h"
#include "dyncomic/layout/xml_reader.h"
#include "dyncomic/page/length.h"
#include "dyncomic/page/page_geometry.h"

namespace dyncomic {
namespace {

// The largest page we accept (A0 is 841 × 1189 mm; PDF itself stops at 200 in).
constexpr double kMaxPageSide = 200 * kPointsPerInch;

enum class Orientation { kAsGiven, kPortrait, kLandscape };

void read_page(const ElementReader& page, Layout& layout) {
  page.children({});
  PageGeometry& g = layout.geometry;
  const auto size = page.string("size");
  const auto width = page.length("width", 1, kMaxPageSide);
  const auto height = page.length("height", 1, kMaxPageSide);
  if (size && (width || height))
    page.fail("size", "give either size or width and height, not both");
  if (size) {
    // A name (A4, Letter, ...) or WIDTHxHEIGHT, as page/length.h reads them;
    // what is wrong with it is said at the attribute.
    PageSize parsed;
    try {
      parsed = parse_page_size(*size);
    } catch (const RequestError& e) {
      page.fail("size", e.message());
    }
    g.width = parsed.width;
    g.height = parsed.height;
  } else if (width || height) {
    if (!width) page.fail("", "<page> has a height but no width");
    if (!height) page.fail("", "<page> has a width but no height");
    g.width = *width;
    g.height = *height;
  }
  const auto orientation = page.choice<Orientation>(
      "orientation",
      {{"portrait", Orientation::kPortrait}, {"landscape", Orientation::kLandscape}});
  if (orientation) {
    const bool landscape = *orientation == Orientation::kLandscape;
    if ((g.width > g.height) != landscape) std::swap(g.width, g.height);
  }
  if (const auto bleed = page.length("bleed", 0, 36)) layout.bleed = *bleed;
  layout.crop_marks =
      page.choice<bool>("crop-marks", {{"true", true}, {"false", false}}).value_or(false);
  if (const auto reading = page.choice<bool>("reading", {{"ltr", false}, {"rtl", true}}))
    g.right_to_left = *reading;
}

void read_margins(const ElementReader& margins, PageGeometry& g) {
  margins.children({});
  if (const auto all = margins.length("all", 0, kMaxPageSide)) {
    g.margin_top = g.margin_right = g.margin_bottom = g.margin_left = *all;
  }
  if (const auto v = margins.length("top", 0, kMaxPageSide)) g.margin_top = *v;
  if (const auto v = margins.length("right", 0, kMaxPageSide)) g.margin_right = *v;
  if (const auto v = margins.length("bottom", 0, kMaxPageSide)) g.margin_bottom = *v;
  if (const auto v = margins.length("left", 0, kMaxPageSide)) g.margin_left = *v;
}

void read_panels(const ElementReader& panels, PageGeometry& g) {
  panels.children({});
  if (const auto v = panels.length("height", 1, kMaxPageSide)) g.panel_height = *v;
  if (const auto v = panels.length("max-height", 1, kMaxPageSide)) {
    if (*v < g.panel_height)
      panels.fail("max-height", "the largest panel height must be at least the panel height");
    g.panel_height_max = *v;
  }
  if (const auto v = panels.length("gutter", 0, kMaxPageSide)) g.gutter = *v;
  if (const auto v = panels.length("row-gutter", 0, kMaxPageSide)) g.row_gutter = *v;
  if (const auto rows = panels.string("rows")) {
    g.rows_per_page = *rows == "auto" ? 0 : panels.integer("rows", 1, 1000).value();
  }
}

void read_caption(const ElementReader& caption, Layout& layout) {
  caption.children({});
  if (const auto v = caption.length("height", 0, kMaxPageSide)) layout.geometry.caption_height = *v;
  if (const auto text = caption.string("text")) layout.caption = *text;
}

void read_band(const ElementReader& band, PageBand& text, double& height) {
  if (const auto v = band.length("height", 0, kMaxPageSide)) height = *v;
  for (const pugi::xml_node child : band.children({"left", "center", "right"})) {
    const ElementReader part(band.file(), child, {});
    part.children({}, /*text_allowed=*/true);
    const std::string_view name = child.name();
    std::string& slot = name == "left" ? text.left : name == "center" ? text.center : text.right;
    slot = part.text();
  }
}

// The floor map's box: 20 mm or more a side, so its numbers stay legible.
constexpr double kMinFloorMapSide = 20 * kPointsPerInch / 25.4;

void read_floor_map(const ElementReader& map, FloorMapPlace& place) {
  map.children({});
  using Position = FloorMapPlace::Position;
  place.position =
      map.choice<Position>("position", {{"header", Position::kHeader}, {"none", Position::kNone}})
          .value_or(Position::kHeader);
  place.width = map.length("width", kMinFloorMapSide, kMaxPageSide).value_or(48 * 72 / 25.4);
  place.height = map.length("height", kMinFloorMapSide, kMaxPageSide).value_or(30 * 72 / 25.4);
}

// The page must hold one row at least, or the planner could never place a panel.
void check_room(const ElementReader& root, const Layout& layout) {
  const PageGeometry& g = layout.geometry;
  if (g.content_width() < g.panel_height * 0.25) {
    root.fail("", str_cat("the margins leave ", std::to_string(static_cast<int>(g.content_width())),
                          " pt of width: too little for a panel"));
  }
  const double row = g.panel_height + g.caption_height;
  if (row > g.content_height() + 1e-6) {
    root.fail("", str_cat("one row (panel height + caption band = ",
                          std::to_string(static_cast<int>(row)), " pt) does not fit the ",
                          std::to_string(static_cast<int>(g.content_height())),
                          " pt left between margins, header and footer"));
  }
  // Whatever else the planner would refuse (rows="N" that do not fit, ...).
  if (const std::string problem = page_geometry_problem(g); !problem.empty())
    root.fail("", problem);
  // A floor map in the header must leave room for one row of the least panels.
  if (layout.floor_map.position == FloorMapPlace::Position::kHeader) {
    PageGeometry with_map = g;
    with_map.header_height = std::max(g.header_height, layout.floor_map.height);
    if (!page_geometry_problem(with_map).empty() ||
        layout.floor_map.width > g.content_width() / 2) {
      root.fail("", str_cat("the floor map (", points_text(layout.floor_map.width), " x ",
                            points_text(layout.floor_map.height),
                            ") in the header leaves no room for a row of panels, or is wider "
                            "than half the page"));
    }
  }
}

}  // namespace

double Layout::mark_space() const { return crop_marks ? kCropMarkSpace : 0; }

Layout parse_layout(std::string_view text, const std::string& file_name) {
  const XmlFile file{std::string(text), file_name};
  const pugi::xml_node root_node = file.root();
  if (std::string_view(root_node.name()) != "layout") {
    throw InputError(
        file.where(root_node),
        str_cat("expected <layout> as the root element, found <", root_node.name(), ">"));
  }
  const ElementReader root(file, root_node, {"name", "description"});
  Layout layout;
  layout.source = file_name;
  layout.name = root.string("name").value_or(std::filesystem::path(file_name).stem().string());
  layout.description = root.string("description").value_or("");
  std::vector<std::string> seen;
  for (const pugi::xml_node child :
       root.children({"page", "margins", "panels", "caption", "header", "footer", "floor-map"})) {
    const std::string name = child.name();
    if (std::find(seen.begin(), seen.end(), name) != seen.end())
      throw InputError(file.where(child), str_cat("<", name, "> given twice"));
    seen.push_back(name);
    if (name == "page") {
      read_page(ElementReader(
                    file, child,
                    {"size", "width", "height", "orientation", "bleed", "crop-marks", "reading"}),
                layout);
    } else if (name == "margins") {
      read_margins(ElementReader(file, child, {"all", "top", "right", "bottom", "left"}),
                   layout.geometry);
    } else if (name == "panels") {
      read_panels(
          ElementReader(file, child, {"height", "max-height", "gutter", "row-gutter", "rows"}),
          layout.geometry);
    } else if (name == "caption") {
      read_caption(ElementReader(file, child, {"height", "text"}), layout);
    } else if (name == "floor-map") {
      read_floor_map(ElementReader(file, child, {"position", "width", "height"}), layout.floor_map);
    } else if (name == "header") {
      read_band(ElementReader(file, child, {"height"}), layout.header,
                layout.geometry.header_height);
    } else {
      read_band(ElementReader(file, child, {"height"}), layout.footer,
                layout.geometry.footer_height);
    }
  }
  check_room(root, layout);
  return layout;
}

Layout read_layout_file(const std::string& path) {
  return parse_layout(read_text_file(path), path);
}

}  // namespace dyncomic
