# Lengths, page sizes and page geometry.
dyncomic_test_suite(page_tests SOURCES length_test.cpp LIBS dyncomic::page)
