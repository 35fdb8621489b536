# compose stage tests (§5.3, §6): synthetic trees with known answers and
# properties against brute force, and the same on the snapshot trees of
# every motion under ../shared/data; what those comics show (pictures_test:
# trajectories that move, travel left to right, every subject drawn).
add_library(dyncomic_compose_test_support STATIC synthetic_tree.cpp layout_checks.cpp)
target_link_libraries(dyncomic_compose_test_support PUBLIC dyncomic::compose GTest::gtest)

dyncomic_test_suite(compose
  SOURCES
    complexity_cuts_test.cpp
    cut_ranges_test.cpp
    cut_selection_test.cpp
    page_planner_test.cpp
    row_wrapping_test.cpp
    timebar_test.cpp
    real_motion_test.cpp
    pictures_test.cpp
  LIBS dyncomic_compose_test_support dyncomic::tree dyncomic_test_motion)
