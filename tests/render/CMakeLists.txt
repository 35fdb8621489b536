# render stage tests: text, panels and documents drawn and read back,
# real motions in every layout and template, several threads at once.
dyncomic_test_suite(render
  SOURCES
    synthetic_scene.cpp
    text_fitting_test.cpp
    shaped_text_test.cpp
    polyline_test.cpp
    panel_painter_test.cpp
    document_renderer_test.cpp
    real_data_test.cpp
    threads_test.cpp
  LIBS dyncomic::render dyncomic_examples dyncomic_test_motion dyncomic_test_pdf)
