# Tests of the tree stage (§5.2).
dyncomic_test_suite(tree
  SOURCES combining_complexity_test.cpp tree_builder_test.cpp tree_threads_test.cpp tree_unchanged_test.cpp
  LIBS dyncomic::tree dyncomic_examples dyncomic_test_motion)
