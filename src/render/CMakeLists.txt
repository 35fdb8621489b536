# Sources of the render stage (Cairo, HarfBuzz, Poppler) are listed here as they land.
dyncomic_stage(render
  SOURCES placeholder.cpp
  DEPENDS dyncomic::layout
  PRIVATE_LIBS PkgConfig::CAIRO PkgConfig::HARFBUZZ PkgConfig::FREETYPE PkgConfig::FONTCONFIG
               PkgConfig::POPPLER_GLIB)
