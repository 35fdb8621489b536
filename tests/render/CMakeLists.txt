dyncomic_test_suite(dyncomic_render_tests
  SOURCES
    synthetic_scene.cpp
    pdf_inspect.cpp
    text_fitting_test.cpp
    shaped_text_test.cpp
    polyline_test.cpp
    panel_painter_test.cpp
    document_renderer_test.cpp
    real_data_test.cpp
    render_cli_test.cpp
    threads_test.cpp
  LIBS dyncomic::render dyncomic_examples dyncomic_test_motion dyncomic_test_cli PkgConfig::POPPLER_GLIB)
