# compose stage tests (§5.3, §6): synthetic trees with known answers and
# properties against brute force.
add_library(dyncomic_compose_test_support STATIC synthetic_tree.cpp layout_checks.cpp)
target_link_libraries(dyncomic_compose_test_support PUBLIC dyncomic::compose GTest::gtest)

dyncomic_test_suite(dyncomic_compose_tests
  SOURCES
    complexity_cuts_test.cpp
    page_planner_test.cpp
    row_wrapping_test.cpp
    timebar_test.cpp
  LIBS dyncomic::compose dyncomic_compose_test_support)

# The same on the snapshot trees of every motion under ../shared/data.
dyncomic_test_suite(dyncomic_compose_real_tests
  SOURCES real_motion_test.cpp
  LIBS dyncomic::pipeline dyncomic_compose_test_support dyncomic_test_motion)

# `dyncomic comic --plan` run as a user runs it.
dyncomic_test_suite(dyncomic_compose_cli_tests
  SOURCES comic_command_test.cpp
  LIBS dyncomic::compose dyncomic::layout dyncomic_test_cli)
target_include_directories(dyncomic_compose_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)

# What the comics of every motion under ../shared/data show (trajectories
# that move, travel left to right, every subject drawn).
dyncomic_test_suite(dyncomic_compose_picture_tests
  SOURCES pictures_test.cpp
  LIBS dyncomic::pipeline dyncomic_test_motion)
