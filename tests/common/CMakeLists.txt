dyncomic_test_suite(common_tests SOURCES text_location_test.cpp LIBS dyncomic::common)
