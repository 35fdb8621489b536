# Lengths, page sizes and page geometry.
dyncomic_test_suite(page SOURCES length_test.cpp LIBS dyncomic::page)
