// Templates (templates/*.xml): the look of a comic — colours, line widths,
// fonts, ghosting, frame style, an optional background sheet from a PDF.
// The format is documented in docs/template-format.md.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dyncomic/common/error.h"
#include "dyncomic/layout/color.h"
#include "dyncomic/layout/data_dirs.h"

namespace dyncomic {

enum class FrameStyle { kNone, kSquare, kRounded };
// How a trajectory shows which way time runs (docs/template-format.md).
enum class DirectionCue { kNone, kArrow, kTaper, kArrowAndTaper };
enum class GroundStyle { kNone, kLine, kShadow };
enum class TextAlign { kLeft, kCenter, kRight };

// A font role: which file, how big, what colour.
struct FontStyle {
  std::string file;    // path of an OpenType/TrueType file, resolved when read
  int face_index = 0;  // face inside a collection (.ttc)
  double size = 8;     // points
  Color color{0, 0, 0, 1};
  TextAlign align = TextAlign::kCenter;
};

struct TrajectoryStyle {
  Color color{0, 0, 0, 1};
  double width = 1.2;        // points
  std::vector<double> dash;  // on/off lengths in points; empty = solid
};

// A page of a PDF drawn (as vectors, through Poppler) under every page.
struct BackgroundSheet {
  std::string pdf;       // resolved path
  int page = 1;          // 1-based
  SourceLocation where;  // of the <background> element, for later errors
};

struct ComicTemplate {
  std::string name;
  std::string description;
  std::string source;  // the file it was read from

  Color page_color{1, 1, 1, 1};  // under everything (and the bleed)
  std::optional<BackgroundSheet> background;

  struct Panel {
    Color fill{1, 1, 1, 1};
    FrameStyle frame = FrameStyle::kSquare;
    Color frame_color{0, 0, 0, 1};
    double frame_width = 1.0;  // points
    double corner_radius = 0;  // points, kRounded
    double padding = 5;        // points between the frame and the picture
  } panel;

  struct Figure {
    Color color{0.1, 0.1, 0.1, 1};
    double width = 2.2;       // limb stroke width, points (thinner for small figures)
    double head_scale = 1.0;  // × the scene's head radius
    // Strength of the earliest key pose (mixed towards the panel fill); the
    // latest is drawn at full strength, the ones between in proportion.
    double ghost_lightest = 0.3;
    // A band of the panel fill around every limb, so crossing limbs and
    // overlapping poses stay apart; points on each side.
    double halo = 0.8;
    // Limbs on the far side (by depth) are mixed this much towards the fill.
    // Off in the shipped templates: near limbs are drawn over far ones, and
    // left and right limbs differ in tone, which a depth fade would blur.
    double far_side_fade = 0;
    // The colours of left and right limbs (the trunk, neck and head take
    // `color`): distinct in tone or tint, so a figure's sides are told apart
    // in every view. Defaults: left limbs `color` mixed kLeftToneDefault
    // towards the panel fill, right limbs `color`.
    std::optional<Color> left_color, right_color;
  } figure;
  // Further subjects' looks (<subject> in <figure>): subject k > 0 of a
  // motion with several takes subjects[(k − 1) % size()]; the first, and
  // all of them when this is empty, take the figure's.
  struct SubjectLook {
    Color color{0.1, 0.1, 0.1, 1};
    std::optional<Color> left_color, right_color;
  };
  std::vector<SubjectLook> subjects;

  std::array<TrajectoryStyle, 2> trajectories{TrajectoryStyle{{0.85, 0.15, 0.2, 1}, 1.3, {}},
                                              TrajectoryStyle{{0.1, 0.35, 0.8, 1}, 1.3, {}}};
  DirectionCue cue = DirectionCue::kArrowAndTaper;
  double cue_size = 4.5;  // arrowhead length, points

  struct Ground {
    GroundStyle style = GroundStyle::kLine;
    Color color{0.55, 0.55, 0.55, 1};
    double width = 0.8;  // points
  } ground;

  FontStyle caption_font, header_font, footer_font;
  // Headings inside the page: a catalog's section and motion headings
  // (<fonts><heading>); where a template names none, the header's font,
  // left-aligned, at kHeadingSizeOfHeader of its size.
  FontStyle heading_font;

  struct Timebar {
    Color axis{0.2, 0.2, 0.2, 1};
    Color link{0.55, 0.55, 0.55, 1};
    double axis_width = 0.8;  // points
  } timebar;
};

// How much lighter (towards the panel fill) left limbs are drawn than right
// ones where a template names no left colour.
inline constexpr double kLeftToneDefault = 0.45;

// A heading's size, where the template names none, as a share of its
// header's: a line under the page's header, a step below it.
inline constexpr double kHeadingSizeOfHeader = 0.9;

// The colours subject `subject` (0-based) is drawn in: its trunk and head,
// its left limbs, its right limbs.
struct FigureColors {
  Color centre, left, right;
};
FigureColors figure_colors(const ComicTemplate& look, int subject);

// Parses a template; relative paths (fonts, background PDF) are looked up
// beside `file_name` first, then in the fonts/ (templates/ for a background)
// of `dirs`, where the default fonts are too.
// Throws InputError (file:line:col) for malformed XML, unknown elements or
// attributes, bad values and files that do not exist.
ComicTemplate parse_template(std::string_view text, const std::string& file_name,
                             const DataDirs& dirs);

// Reads and parses the template file at `path`.
ComicTemplate read_template_file(const std::string& path, const DataDirs& dirs);

}  // namespace dyncomic
