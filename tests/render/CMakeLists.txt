dyncomic_test_suite(dyncomic_render_tests
  SOURCES
    synthetic_scene.cpp
    pdf_inspect.cpp
    text_fitting_test.cpp
    shaped_text_test.cpp
    polyline_test.cpp
    panel_painter_test.cpp
    document_renderer_test.cpp
  LIBS dyncomic::render PkgConfig::POPPLER_GLIB)
