# The render stage: Cairo drawing of Scene2D panels and pages, text shaped by
# HarfBuzz with FreeType fonts (fontconfig fallback), background sheets through
# Poppler → PDF / SVG / PNG; qpdf finishes PDFs (page boxes, annotations);
# libpng writes PNGs of several pages a page at a time.
dyncomic_stage(render
  SOURCES
    output_format.cpp
    font_face.cpp
    shaped_text.cpp
    text_fitting.cpp
    text_box.cpp
    polyline.cpp
    panel_painter.cpp
    background_sheet.cpp
    pdf_boxes.cpp
    render_surface.cpp
    png_stream.cpp
    document_renderer.cpp
  # Cairo, HarfBuzz and FreeType types appear in the stage's headers
  # (render/panel_painter.h, render/shaped_text.h).
  DEPENDS dyncomic::document PkgConfig::CAIRO PkgConfig::HARFBUZZ PkgConfig::FREETYPE
  PRIVATE_LIBS PkgConfig::POPPLER_GLIB PkgConfig::FONTCONFIG PkgConfig::QPDF PkgConfig::LIBPNG)
# qpdf 11.3's JSON.hh holds std::vector<JSON> inside JSON itself, which
# Clang 14 refuses in C++20 mode (the vector's constexpr destructor is
# instantiated on an incomplete type); the file needs nothing of C++20.
if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  set_source_files_properties(pdf_boxes.cpp PROPERTIES COMPILE_OPTIONS -std=c++17)
endif()
