#include "dyncomic/layout/comic_template.h"

#include <algorithm>
#include <filesystem>
#include <optional>

#include "dyncomic/common/str_cat.h"
#include "dyncomic/layout/resources.h"
#include "dyncomic/layout/xml_reader.h"

namespace dyncomic {
namespace {

namespace fs = std::filesystem;

// Sizes that no sane template exceeds; they keep a typo ("120pt" limbs) from
// producing a page of ink. Points.
constexpr double kMaxStroke = 36;
constexpr double kMaxFontSize = 144;

// The shipped default face: DejaVu covers Latin, Greek, Cyrillic and more.
constexpr std::string_view kDefaultFontFile = "dejavu/DejaVuSans.ttf";
constexpr std::string_view kDefaultBoldFontFile = "dejavu/DejaVuSans-Bold.ttf";

// A file the template names: beside the template, else in the shipped
// `folder` of the data directories.
std::string resolve(const ElementReader& element, std::string_view attribute,
                    const std::string& value, std::string_view folder, const DataDirs& dirs) {
  const fs::path given(value);
  std::vector<fs::path> candidates;
  if (given.is_absolute()) {
    candidates.push_back(given);
  } else {
    candidates.push_back(element.file().directory() / given);
    if (const fs::path shipped = find_data_file(dirs, fs::path(folder) / given); !shipped.empty())
      candidates.push_back(shipped);
  }
  for (const fs::path& candidate : candidates) {
    std::error_code error;
    if (fs::is_regular_file(candidate, error)) return candidate.lexically_normal().string();
  }
  element.fail(
      attribute,
      str_cat("file ", quote_value(value), " not found (looked beside the template",
              given.is_absolute() ? std::string() : str_cat(" and in the shipped ", folder, "/"),
              ")"));
}

std::string default_font(const DataDirs& dirs, std::string_view relative) {
  const fs::path found = find_data_file(dirs, fs::path("fonts") / relative);
  return found.empty() ? std::string() : found.string();
}

void read_page(const ElementReader& e, ComicTemplate& t) {
  e.children({});
  if (const auto c = e.color("color")) t.page_color = *c;
}

void read_background(const ElementReader& e, ComicTemplate& t, const DataDirs& dirs) {
  e.children({});
  const auto pdf = e.string("pdf");
  if (!pdf) e.fail("", "<background> needs a pdf=\"FILE\" attribute");
  BackgroundSheet sheet;
  sheet.pdf = resolve(e, "pdf", *pdf, "templates", dirs);
  sheet.page = e.integer("page", 1, 100000).value_or(1);
  sheet.where = e.file().where(e.node(), e.string("page") ? "page" : "pdf");
  t.background = sheet;
}

void read_panel(const ElementReader& e, ComicTemplate::Panel& p) {
  e.children({});
  if (const auto v = e.color("fill")) p.fill = *v;
  if (const auto v = e.choice<FrameStyle>("frame", {{"none", FrameStyle::kNone},
                                                    {"square", FrameStyle::kSquare},
                                                    {"rounded", FrameStyle::kRounded}}))
    p.frame = *v;
  if (const auto v = e.color("frame-color")) p.frame_color = *v;
  if (const auto v = e.length("frame-width", 0, kMaxStroke)) p.frame_width = *v;
  if (const auto v = e.length("corner-radius", 0, 72)) p.corner_radius = *v;
  if (const auto v = e.length("padding", 0, 72)) p.padding = *v;
}

void read_figure(const ElementReader& e, ComicTemplate& t) {
  ComicTemplate::Figure& f = t.figure;
  if (const auto v = e.color("color")) f.color = *v;
  f.left_color = e.color("left-color");
  f.right_color = e.color("right-color");
  if (const auto v = e.length("width", 0.05, kMaxStroke)) f.width = *v;
  if (const auto v = e.number("head-scale", 0, 4)) f.head_scale = *v;
  if (const auto v = e.number("ghost-lightest", 0, 1)) f.ghost_lightest = *v;
  if (const auto v = e.length("halo", 0, kMaxStroke)) f.halo = *v;
  if (const auto v = e.number("far-side-fade", 0, 1)) f.far_side_fade = *v;
  for (const pugi::xml_node child : e.children({"subject"})) {
    const ElementReader subject(e.file(), child, {"color", "left-color", "right-color"});
    subject.children({});
    ComicTemplate::SubjectLook look;
    look.color = subject.color("color").value_or(f.color);
    look.left_color = subject.color("left-color");
    look.right_color = subject.color("right-color");
    t.subjects.push_back(look);
  }
}

void read_trajectory(const ElementReader& e, TrajectoryStyle& s) {
  e.children({});
  if (const auto v = e.color("color")) s.color = *v;
  if (const auto v = e.length("width", 0.05, kMaxStroke)) s.width = *v;
  if (const auto v = e.lengths("dash")) {
    if (v->size() % 2 != 0) e.fail("dash", "a dash pattern needs on/off pairs (an even count)");
    if (!v->empty() && std::all_of(v->begin(), v->end(), [](double d) { return d <= 0; }))
      e.fail("dash", "a dash pattern needs some length above zero");
    s.dash = *v;
  }
}

void read_trajectories(const ElementReader& e, ComicTemplate& t) {
  if (const auto v = e.choice<DirectionCue>("cue", {{"none", DirectionCue::kNone},
                                                    {"arrow", DirectionCue::kArrow},
                                                    {"taper", DirectionCue::kTaper},
                                                    {"arrow+taper", DirectionCue::kArrowAndTaper}}))
    t.cue = *v;
  if (const auto v = e.length("cue-size", 0.5, 72)) t.cue_size = *v;
  for (const pugi::xml_node child : e.children({"first", "second"})) {
    const bool first = std::string_view(child.name()) == "first";
    read_trajectory(ElementReader(e.file(), child, {"color", "width", "dash"}),
                    t.trajectories[first ? 0 : 1]);
  }
}

void read_ground(const ElementReader& e, ComicTemplate::Ground& g) {
  e.children({});
  if (const auto v = e.choice<GroundStyle>("style", {{"none", GroundStyle::kNone},
                                                     {"line", GroundStyle::kLine},
                                                     {"shadow", GroundStyle::kShadow}}))
    g.style = *v;
  if (const auto v = e.color("color")) g.color = *v;
  if (const auto v = e.length("width", 0, kMaxStroke)) g.width = *v;
}

void read_font(const ElementReader& e, FontStyle& f, const DataDirs& dirs) {
  e.children({});
  if (const auto v = e.string("file")) f.file = resolve(e, "file", *v, "fonts", dirs);
  if (const auto v = e.integer("face", 0, 1000)) f.face_index = *v;
  if (const auto v = e.length("size", 1, kMaxFontSize)) f.size = *v;
  if (const auto v = e.color("color")) f.color = *v;
  if (const auto v = e.choice<TextAlign>("align", {{"left", TextAlign::kLeft},
                                                   {"center", TextAlign::kCenter},
                                                   {"right", TextAlign::kRight}}))
    f.align = *v;
}

// Returns whether <heading> was given.
bool read_fonts(const ElementReader& e, ComicTemplate& t, const DataDirs& dirs) {
  if (const auto file = e.string("file")) {
    const std::string path = resolve(e, "file", *file, "fonts", dirs);
    t.caption_font.file = t.header_font.file = t.footer_font.file = path;
  }
  std::optional<pugi::xml_node> heading;
  for (const pugi::xml_node child : e.children({"caption", "header", "footer", "heading"})) {
    const std::string_view role = child.name();
    if (role == "heading") {
      heading = child;  // read below, from the header's font
      continue;
    }
    FontStyle& font = role == "caption"  ? t.caption_font
                      : role == "header" ? t.header_font
                                         : t.footer_font;
    read_font(ElementReader(e.file(), child, {"file", "face", "size", "color", "align"}), font,
              dirs);
  }
  if (!heading) return false;
  // A heading names only what differs from the header.
  t.heading_font = t.header_font;
  t.heading_font.align = TextAlign::kLeft;
  read_font(ElementReader(e.file(), *heading, {"file", "face", "size", "color", "align"}),
            t.heading_font, dirs);
  return true;
}

void read_timebar(const ElementReader& e, ComicTemplate::Timebar& b) {
  e.children({});
  if (const auto v = e.color("axis-color")) b.axis = *v;
  if (const auto v = e.color("link-color")) b.link = *v;
  if (const auto v = e.length("axis-width", 0, kMaxStroke)) b.axis_width = *v;
}

ComicTemplate default_template(const DataDirs& dirs) {
  ComicTemplate t;
  t.caption_font = {
      default_font(dirs, kDefaultFontFile), 0, 6.5, {0.2, 0.2, 0.2, 1}, TextAlign::kCenter};
  t.header_font = {
      default_font(dirs, kDefaultBoldFontFile), 0, 10, {0, 0, 0, 1}, TextAlign::kCenter};
  t.footer_font = {
      default_font(dirs, kDefaultFontFile), 0, 7, {0.3, 0.3, 0.3, 1}, TextAlign::kCenter};
  return t;
}

}  // namespace

ComicTemplate parse_template(std::string_view text, const std::string& file_name,
                             const DataDirs& dirs) {
  const XmlFile file{std::string(text), file_name};
  const pugi::xml_node root_node = file.root();
  if (std::string_view(root_node.name()) != "template") {
    throw InputError(
        file.where(root_node),
        str_cat("expected <template> as the root element, found <", root_node.name(), ">"));
  }
  const ElementReader root(file, root_node, {"name", "description"});
  ComicTemplate t = default_template(dirs);
  t.source = file_name;
  t.name = root.string("name").value_or(fs::path(file_name).stem().string());
  t.description = root.string("description").value_or("");
  std::vector<std::string> seen;
  bool heading = false;
  for (const pugi::xml_node child : root.children({"page", "background", "panel", "figure",
                                                   "trajectories", "ground", "fonts", "timebar"})) {
    const std::string name = child.name();
    if (std::find(seen.begin(), seen.end(), name) != seen.end())
      throw InputError(file.where(child), str_cat("<", name, "> given twice"));
    seen.push_back(name);
    if (name == "page") {
      read_page(ElementReader(file, child, {"color"}), t);
    } else if (name == "background") {
      read_background(ElementReader(file, child, {"pdf", "page"}), t, dirs);
    } else if (name == "panel") {
      read_panel(ElementReader(
                     file, child,
                     {"fill", "frame", "frame-color", "frame-width", "corner-radius", "padding"}),
                 t.panel);
    } else if (name == "figure") {
      read_figure(ElementReader(file, child,
                                {"color", "left-color", "right-color", "width", "head-scale",
                                 "ghost-lightest", "halo", "far-side-fade"}),
                  t);
    } else if (name == "trajectories") {
      read_trajectories(ElementReader(file, child, {"cue", "cue-size"}), t);
    } else if (name == "ground") {
      read_ground(ElementReader(file, child, {"style", "color", "width"}), t.ground);
    } else if (name == "fonts") {
      heading = read_fonts(ElementReader(file, child, {"file"}), t, dirs);
    } else {
      read_timebar(ElementReader(file, child, {"axis-color", "link-color", "axis-width"}),
                   t.timebar);
    }
  }
  if (!heading) {
    t.heading_font = t.header_font;
    t.heading_font.size = t.header_font.size * kHeadingSizeOfHeader;
    t.heading_font.align = TextAlign::kLeft;
  }
  for (const FontStyle* font : {&t.caption_font, &t.header_font, &t.footer_font}) {
    if (font->file.empty()) {
      throw InputError({file_name, 0, 0},
                       str_cat("no font given and the shipped fonts/", kDefaultFontFile,
                               " is in none of the data folders searched"));
    }
  }
  return t;
}

ComicTemplate read_template_file(const std::string& path, const DataDirs& dirs) {
  return parse_template(read_text_file(path), path, dirs);
}

FigureColors figure_colors(const ComicTemplate& look, int subject) {
  Color centre = look.figure.color;
  std::optional<Color> left = look.figure.left_color, right = look.figure.right_color;
  if (subject > 0 && !look.subjects.empty()) {
    const auto& s = look.subjects[static_cast<std::size_t>(subject - 1) % look.subjects.size()];
    centre = s.color;
    left = s.left_color;
    right = s.right_color;
  }
  return {centre, left.value_or(mix(centre, look.panel.fill, kLeftToneDefault)),
          right.value_or(centre)};
}

}  // namespace dyncomic
