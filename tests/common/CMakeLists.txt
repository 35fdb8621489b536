dyncomic_test_suite(common SOURCES text_location_test.cpp utf8_test.cpp worker_pool_test.cpp LIBS dyncomic::common)
