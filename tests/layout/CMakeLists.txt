dyncomic_test_suite(layout
  SOURCES layout_test.cpp template_test.cpp resources_test.cpp color_test.cpp
  LIBS dyncomic::layout)
