# The notes stage: WebVTT and SubRip cue files, the malformed corpus.
dyncomic_test_suite(notes
  SOURCES cues_test.cpp
  LIBS dyncomic::notes)
