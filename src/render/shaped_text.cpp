#include "dyncomic/render/shaped_text.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <set>
#include <utility>

#include "dyncomic/common/error.h"
#include "dyncomic/common/str_cat.h"

namespace dyncomic {
namespace {

constexpr char32_t kReplacement = 0xFFFD;

struct Decoded {
  char32_t c;
  std::size_t offset, length;  // bytes in the text
};

// UTF-8 → code points; an invalid sequence becomes U+FFFD over one byte.
std::vector<Decoded> decode_utf8(std::string_view text) {
  std::vector<Decoded> result;
  std::size_t i = 0;
  const auto byte = [&](std::size_t at) { return static_cast<unsigned char>(text[at]); };
  while (i < text.size()) {
    const unsigned char lead = byte(i);
    std::size_t length = 0;
    char32_t c = 0, minimum = 0;
    if (lead < 0x80) {
      length = 1, c = lead;
    } else if ((lead & 0xE0) == 0xC0) {
      length = 2, c = lead & 0x1Fu, minimum = 0x80;
    } else if ((lead & 0xF0) == 0xE0) {
      length = 3, c = lead & 0x0Fu, minimum = 0x800;
    } else if ((lead & 0xF8) == 0xF0) {
      length = 4, c = lead & 0x07u, minimum = 0x10000;
    }
    bool valid = length > 0 && i + length <= text.size();
    for (std::size_t k = 1; valid && k < length; ++k) {
      if ((byte(i + k) & 0xC0) != 0x80) valid = false;
      c = (c << 6) | (byte(i + k) & 0x3Fu);
    }
    if (valid && (c < minimum || c > 0x10FFFF || (c >= 0xD800 && c <= 0xDFFF))) valid = false;
    if (!valid) length = 1, c = kReplacement;
    result.push_back({c, i, length});
    i += length;
  }
  return result;
}

// The text with every invalid sequence replaced by U+FFFD, so HarfBuzz and
// Cairo (whose text layer needs valid UTF-8) see the same characters.
std::string valid_utf8(std::string_view text) {
  std::string result;
  result.reserve(text.size());
  for (const Decoded& d : decode_utf8(text)) {
    if (d.c == kReplacement && d.length == 1) {
      result += "\xEF\xBF\xBD";
    } else {
      result.append(text.substr(d.offset, d.length));
    }
  }
  return result;
}

// Characters that draw nothing of their own (controls, joiners, variation
// selectors, marks of bidi): HarfBuzz hides them, so they need no glyph.
bool is_invisible(char32_t c) {
  return c < 0x20 || (c >= 0x7F && c < 0xA0) || c == 0xAD || (c >= 0x200B && c <= 0x200F) ||
         (c >= 0x202A && c <= 0x202E) || (c >= 0x2060 && c <= 0x206F) ||
         (c >= 0xFE00 && c <= 0xFE0F) || c == 0xFEFF || (c >= 0xE0100 && c <= 0xE01EF);
}

// Combining marks stay with their base character's face.
bool is_combining(char32_t c) {
  return (c >= 0x0300 && c <= 0x036F) || (c >= 0x1AB0 && c <= 0x1AFF) ||
         (c >= 0x1DC0 && c <= 0x1DFF) || (c >= 0x20D0 && c <= 0x20FF) ||
         (c >= 0xFE20 && c <= 0xFE2F) || c == 0x3099 || c == 0x309A;
}

// A language hint for fontconfig, so Han characters come from a face drawn
// for the text's language: kana means Japanese, Hangul Korean.
std::string language_of(const std::vector<Decoded>& text) {
  for (const Decoded& d : text) {
    if ((d.c >= 0x3040 && d.c <= 0x30FF) || (d.c >= 0x31F0 && d.c <= 0x31FF) ||
        (d.c >= 0xFF66 && d.c <= 0xFF9F))
      return "ja";
    if ((d.c >= 0xAC00 && d.c <= 0xD7AF) || (d.c >= 0x1100 && d.c <= 0x11FF) ||
        (d.c >= 0x3130 && d.c <= 0x318F))
      return "ko";
  }
  return "";
}

std::string describe(char32_t c, std::string_view utf8) {
  char code[16];
  std::snprintf(code, sizeof code, "U+%04X", static_cast<unsigned>(c));
  return str_cat(code, " '", utf8, "'");
}

struct Item {
  const FontFace* face;
  std::size_t begin, end;  // bytes
};

// Splits the text into runs of one face each: the primary where it has the
// glyph, else the face already in use if it has it, else a fallback.
std::vector<Item> itemize(std::string_view text, const FontFace& primary,
                          const TextOrigin& origin) {
  const std::vector<Decoded> chars = decode_utf8(text);
  const std::string language = language_of(chars);
  std::vector<Item> items;
  for (const Decoded& d : chars) {
    const FontFace* face = nullptr;
    const FontFace* current = items.empty() ? nullptr : items.back().face;
    if (is_invisible(d.c) || is_combining(d.c)) {
      face = current != nullptr ? current : &primary;
    } else if (primary.has_glyph(d.c)) {
      // Spaces and punctuation that both faces have stay in the current run.
      face = current != nullptr && current != &primary && d.c < 0x80 && current->has_glyph(d.c)
                 ? current
                 : &primary;
    } else if (current != nullptr && current->has_glyph(d.c)) {
      face = current;
    } else {
      face = fallback_font_face(d.c, primary, language);
      if (face == nullptr) {
        origin.fail(str_cat("no installed font has a glyph for ",
                            describe(d.c, text.substr(d.offset, d.length)), " in \"", text,
                            "\" (the template's font ", primary.path,
                            " lacks it and fontconfig found none; install a font for this script, "
                            "such as fonts-noto-cjk for Japanese, Chinese and Korean)"));
      }
    }
    if (current == face) {
      items.back().end = d.offset + d.length;
    } else {
      items.push_back({face, d.offset, d.offset + d.length});
    }
  }
  return items;
}

GlyphRun shape_item(std::string_view text, const Item& item, double scale, double& pen_x) {
  GlyphRun run;
  run.face = item.face;
  run.utf8 = std::string(text.substr(item.begin, item.end - item.begin));
  hb_buffer_t* buffer = hb_buffer_create();
  // The whole line is context (for shaping across the run's edges); clusters
  // are byte offsets into it.
  hb_buffer_add_utf8(buffer, text.data(), static_cast<int>(text.size()),
                     static_cast<unsigned>(item.begin), static_cast<int>(item.end - item.begin));
  hb_buffer_guess_segment_properties(buffer);
  hb_buffer_set_cluster_level(buffer, HB_BUFFER_CLUSTER_LEVEL_MONOTONE_CHARACTERS);
  hb_shape(item.face->hb, buffer, nullptr, 0);
  unsigned count = 0;
  const hb_glyph_info_t* infos = hb_buffer_get_glyph_infos(buffer, &count);
  const hb_glyph_position_t* positions = hb_buffer_get_glyph_positions(buffer, &count);
  run.backward = HB_DIRECTION_IS_BACKWARD(hb_buffer_get_direction(buffer));
  run.glyphs.reserve(count);
  std::set<std::size_t> starts;
  for (unsigned i = 0; i < count; ++i) {
    run.glyphs.push_back({infos[i].codepoint, pen_x + positions[i].x_offset * scale,
                          -positions[i].y_offset * scale});
    pen_x += positions[i].x_advance * scale;
    starts.insert(infos[i].cluster - item.begin);
  }
  // Cairo's clusters: consecutive glyphs of one HarfBuzz cluster and the
  // bytes from its start to the next cluster's start.
  const auto bytes_of = [&](std::size_t start) {
    const auto next = starts.upper_bound(start);
    return static_cast<int>((next == starts.end() ? run.utf8.size() : *next) - start);
  };
  for (unsigned i = 0; i < count;) {
    const unsigned cluster = infos[i].cluster;
    int glyphs = 0;
    while (i < count && infos[i].cluster == cluster) {
      ++glyphs;
      ++i;
    }
    run.clusters.push_back({bytes_of(cluster - item.begin), glyphs});
  }
  // A first cluster that does not start at byte 0 (text HarfBuzz dropped
  // entirely) would break Cairo's mapping: give those bytes to it.
  if (!starts.empty() && *starts.begin() != 0 && !run.clusters.empty()) {
    (run.backward ? run.clusters.back() : run.clusters.front()).num_bytes +=
        static_cast<int>(*starts.begin());
  }
  hb_buffer_destroy(buffer);
  return run;
}

}  // namespace

ShapedLine shape_line(std::string_view utf8, const FontFace& primary, double size,
                      const TextOrigin& origin) {
  const std::string text = valid_utf8(utf8);
  ShapedLine line;
  line.size = size;
  line.ascent = primary.ascender * size;
  line.descent = primary.descender * size;
  double pen_x = 0;
  for (const Item& item : itemize(text, primary, origin)) {
    line.runs.push_back(shape_item(text, item, size / item.face->units_per_em, pen_x));
    line.ascent = std::max(line.ascent, item.face->ascender * size);
    line.descent = std::max(line.descent, item.face->descender * size);
  }
  line.width = pen_x;
  return line;
}

double measure_line(std::string_view utf8, const FontFace& primary, const TextOrigin& origin) {
  return shape_line(utf8, primary, 1.0, origin).width;
}

void draw_line(cairo_t* cr, const ShapedLine& line, double x, double baseline, const Color& color) {
  cairo_save(cr);
  cairo_set_source_rgba(cr, color.r, color.g, color.b, color.a);
  for (const GlyphRun& run : line.runs) {
    if (run.glyphs.empty()) continue;
    std::vector<cairo_glyph_t> glyphs = run.glyphs;
    for (cairo_glyph_t& g : glyphs) {
      g.x += x;
      g.y += baseline;
    }
    cairo_set_font_face(cr, run.face->cairo);
    cairo_set_font_size(cr, line.size);
    cairo_show_text_glyphs(cr, run.utf8.data(), static_cast<int>(run.utf8.size()), glyphs.data(),
                           static_cast<int>(glyphs.size()), run.clusters.data(),
                           static_cast<int>(run.clusters.size()),
                           run.backward ? CAIRO_TEXT_CLUSTER_FLAG_BACKWARD
                                        : static_cast<cairo_text_cluster_flags_t>(0));
  }
  cairo_restore(cr);
}

void set_text_options(cairo_t* cr) {
  cairo_font_options_t* options = cairo_font_options_create();
  cairo_font_options_set_hint_style(options, CAIRO_HINT_STYLE_NONE);
  cairo_font_options_set_hint_metrics(options, CAIRO_HINT_METRICS_OFF);
  cairo_font_options_set_antialias(options, CAIRO_ANTIALIAS_GRAY);
  cairo_set_font_options(cr, options);
  cairo_font_options_destroy(options);
}

}  // namespace dyncomic
