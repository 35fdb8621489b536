# The document stage: comic pages, captions, the time-bar document.
dyncomic_test_suite(document
  SOURCES captions_test.cpp comic_pages_test.cpp floor_map_test.cpp full_pages_test.cpp
    timebar_document_test.cpp timecode_test.cpp
  LIBS dyncomic::document dyncomic_test_motion)
