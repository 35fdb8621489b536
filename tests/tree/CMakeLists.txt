# Tests of the tree stage (§5.2) and of `dyncomic tree` (run as a user would).
dyncomic_test_suite(dyncomic_tree_tests
  SOURCES
    combining_complexity_test.cpp
    tree_builder_test.cpp
    tree_command_test.cpp
  LIBS dyncomic::tree dyncomic_examples dyncomic_test_motion dyncomic_test_cli)
