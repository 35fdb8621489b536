# explore stage tests: the page's data and its escaping, on the shipped
# example's tree (the page in a browser: tests/browser/).
dyncomic_test_suite(explore
  SOURCES catalog_page_test.cpp explorer_page_test.cpp
  LIBS dyncomic::explore dyncomic_test_motion)
