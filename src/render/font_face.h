// Fonts for drawing text: FreeType loads them, HarfBuzz shapes with them,
// Cairo draws (and embeds) their glyphs. Fallback for scripts a template's
// font lacks goes through fontconfig.
#pragma once

#include <string>
#include <string_view>

#include <cairo.h>
#include <ft2build.h>
#include <hb.h>
#include FT_FREETYPE_H

namespace dyncomic {

// One loaded face. Faces live as long as the process: Cairo keeps font faces
// in its caches after the surfaces that used them are gone, so unloading a
// FreeType face under it would be unsafe.
//
// Safe to use from several threads at once: HarfBuzz shapes with its own
// copy of the font file (an hb_font_t is immutable once made), only Cairo
// uses the FreeType face after loading (and locks it while it does), and
// the members do not change.
struct FontFace {
  std::string path;
  int index = 0;
  FT_Face ft = nullptr;     // for Cairo; read only for its family name afterwards
  hb_font_t* hb = nullptr;  // scaled to units_per_em: positions in font units
  cairo_font_face_t* cairo = nullptr;
  double units_per_em = 1000;
  double ascender = 0.8, descender = 0.2;  // per em, both positive (typographic, from hhea/OS/2)

  // Whether the face has a glyph for `c`.
  bool has_glyph(char32_t c) const;
};

// The face `index` of the font file at `path`, loaded once per process
// (the cache is guarded: any thread may ask). Throws InputError naming
// `path` when it cannot be loaded.
const FontFace& load_font_face(const std::string& path, int index = 0);

// A system font (through fontconfig) with a glyph for `c`, preferring one
// like `primary` and the language `language` ("ja", "ko", "zh" or ""),
// or nullptr when no installed font has one. Cached per character (guarded).
const FontFace* fallback_font_face(char32_t c, const FontFace& primary, std::string_view language);

}  // namespace dyncomic
