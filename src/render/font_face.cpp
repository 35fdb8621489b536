#include "dyncomic/render/font_face.h"

#include <map>
#include <memory>
#include <mutex>
#include <new>
#include <tuple>
#include <utility>

#include <cairo-ft.h>
#include <fontconfig/fontconfig.h>
#include <hb.h>

#include FT_TRUETYPE_TABLES_H

#include "dyncomic/common/error.h"
#include "dyncomic/common/str_cat.h"

namespace dyncomic {
namespace {

// Fallback ascent and descent (per em) when a font's tables give none.
constexpr double kDefaultAscender = 0.8;
constexpr double kDefaultDescender = 0.2;

// Guards the loaded faces and the FreeType library, which FreeType allows
// to be shared by threads as long as faces are created one at a time.
std::mutex& faces_mutex() {
  static std::mutex mutex;
  return mutex;
}

// Guards the fallback cache (and the fontconfig searches that fill it).
std::mutex& fallback_mutex() {
  static std::mutex mutex;
  return mutex;
}

FT_Library freetype() {
  // One library for the process, never released (see FontFace); created
  // under faces_mutex().
  static FT_Library library = [] {
    FT_Library lib = nullptr;
    // FreeType fails to start only when memory runs out.
    if (FT_Init_FreeType(&lib) != 0) throw std::bad_alloc();
    return lib;
  }();
  return library;
}

// Never destroyed, as the faces in it (FontFace): Cairo may use them up to
// the process's very end.
std::map<std::pair<std::string, int>, std::unique_ptr<FontFace>>& loaded_faces() {
  static auto* faces = new std::map<std::pair<std::string, int>, std::unique_ptr<FontFace>>;
  return *faces;
}

// Typographic ascent and descent: OS/2 when present (what layout engines
// use), else hhea, else FreeType's.
void read_metrics(FontFace& face) {
  const double upem = face.units_per_em;
  double ascender = face.ft->ascender / upem;
  double descender = -face.ft->descender / upem;
  if (const auto* os2 = static_cast<const TT_OS2*>(FT_Get_Sfnt_Table(face.ft, FT_SFNT_OS2));
      os2 != nullptr && os2->version != 0xFFFF && os2->sTypoAscender > 0) {
    ascender = os2->sTypoAscender / upem;
    descender = -os2->sTypoDescender / upem;
  }
  face.ascender = ascender > 0 ? ascender : kDefaultAscender;
  face.descender = descender > 0 ? descender : kDefaultDescender;
}

}  // namespace

bool FontFace::has_glyph(char32_t c) const {
  hb_codepoint_t glyph = 0;
  return hb_font_get_nominal_glyph(hb, c, &glyph) != 0 && glyph != 0;
}

const FontFace& load_font_face(const std::string& path, int index) {
  const std::lock_guard<std::mutex> lock(faces_mutex());
  auto& faces = loaded_faces();
  const auto key = std::make_pair(path, index);
  if (const auto found = faces.find(key); found != faces.end()) return *found->second;

  auto face = std::make_unique<FontFace>();
  face->path = path;
  face->index = index;
  if (FT_New_Face(freetype(), path.c_str(), index, &face->ft) != 0) {
    throw InputError({path, 0, 0}, str_cat("cannot load font face ", std::to_string(index),
                                           " (not an OpenType/TrueType font?)"));
  }
  if (!FT_IS_SCALABLE(face->ft)) {
    FT_Done_Face(face->ft);
    throw InputError({path, 0, 0}, "is a bitmap font; dyncomic needs a scalable (outline) font");
  }
  face->units_per_em = face->ft->units_per_EM > 0 ? face->ft->units_per_EM : 1000;
  read_metrics(*face);
  // HarfBuzz reads the font file on its own (not through the FreeType face,
  // which Cairo locks while it draws) and shapes in font units (no
  // hinting), so text measures the same at every size and resolution.
  hb_blob_t* blob = hb_blob_create_from_file_or_fail(path.c_str());
  if (blob == nullptr) {
    FT_Done_Face(face->ft);
    throw InputError({path, 0, 0}, "cannot be read");
  }
  hb_face_t* hb_face = hb_face_create(blob, static_cast<unsigned>(index));
  hb_blob_destroy(blob);
  face->hb = hb_font_create(hb_face);
  hb_face_destroy(hb_face);
  hb_font_make_immutable(face->hb);
  const int upem = static_cast<int>(face->units_per_em);
  hb_font_set_scale(face->hb, upem, upem);
  face->cairo = cairo_ft_font_face_create_for_ft_face(face->ft, FT_LOAD_NO_HINTING);
  return *faces.emplace(key, std::move(face)).first->second;
}

const FontFace* fallback_font_face(char32_t c, const FontFace& primary, std::string_view language) {
  const std::lock_guard<std::mutex> lock(fallback_mutex());
  static std::map<std::tuple<char32_t, std::string, std::string>, const FontFace*> cache;
  const auto key = std::make_tuple(c, primary.path, std::string(language));
  if (const auto found = cache.find(key); found != cache.end()) return found->second;

  static FcConfig* config = [] {
    if (FcInit() == FcFalse) return static_cast<FcConfig*>(nullptr);
    return FcConfigGetCurrent();
  }();
  const FontFace* result = nullptr;
  if (config != nullptr) {
    FcPattern* pattern = FcPatternCreate();
    FcCharSet* wanted = FcCharSetCreate();
    FcCharSetAddChar(wanted, c);
    FcPatternAddCharSet(pattern, FC_CHARSET, wanted);
    if (primary.ft->family_name != nullptr) {
      FcPatternAddString(pattern, FC_FAMILY,
                         reinterpret_cast<const FcChar8*>(primary.ft->family_name));
    }
    if (!language.empty()) {
      FcPatternAddString(pattern, FC_LANG,
                         reinterpret_cast<const FcChar8*>(std::string(language).c_str()));
    }
    FcPatternAddBool(pattern, FC_SCALABLE, FcTrue);
    FcConfigSubstitute(config, pattern, FcMatchPattern);
    FcDefaultSubstitute(pattern);
    FcResult status = FcResultMatch;
    FcFontSet* sorted = FcFontSort(config, pattern, FcFalse, nullptr, &status);
    for (int i = 0; sorted != nullptr && i < sorted->nfont && result == nullptr; ++i) {
      FcPattern* font = sorted->fonts[i];
      FcCharSet* coverage = nullptr;
      FcChar8* file = nullptr;
      int index = 0;
      FcBool scalable = FcFalse;
      if (FcPatternGetCharSet(font, FC_CHARSET, 0, &coverage) != FcResultMatch ||
          FcCharSetHasChar(coverage, c) == FcFalse ||
          FcPatternGetString(font, FC_FILE, 0, &file) != FcResultMatch)
        continue;
      if (FcPatternGetBool(font, FC_SCALABLE, 0, &scalable) == FcResultMatch && !scalable) continue;
      FcPatternGetInteger(font, FC_INDEX, 0, &index);
      try {
        const FontFace& face = load_font_face(reinterpret_cast<const char*>(file), index);
        if (face.has_glyph(c)) result = &face;
      } catch (const InputError&) {
        // An unreadable system font: try the next one.
      }
    }
    if (sorted != nullptr) FcFontSetDestroy(sorted);
    FcCharSetDestroy(wanted);
    FcPatternDestroy(pattern);
  }
  cache.emplace(key, result);
  return result;
}

}  // namespace dyncomic
