find_package(GTest REQUIRED)
include(GoogleTest)

# Support code shared by the test suites:
# - dyncomic_test_data: the real-data helper (support/shared_data.h);
# - dyncomic_test_motion: motions read through motion/load.h (support/motion_files.h),
#   two-subject files joined at test time (support/two_subjects.h);
# - dyncomic_test_pdf: reads produced PDFs back through Poppler (support/pdf_inspect.h);
# - dyncomic_test_cli: runs the built `dyncomic` like a user (support/run_command.h).
add_library(dyncomic_test_data STATIC support/shared_data.cpp)
target_include_directories(dyncomic_test_data PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(dyncomic_test_data PUBLIC
  DYNCOMIC_SHARED_DATA="${DYNCOMIC_SHARED_DATA}"
  DYNCOMIC_TEST_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  DYNCOMIC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(dyncomic_test_data PUBLIC GTest::gtest)

add_library(dyncomic_test_motion STATIC support/motion_files.cpp support/two_subjects.cpp)
target_link_libraries(dyncomic_test_motion PUBLIC dyncomic_test_data dyncomic::motion)

add_library(dyncomic_test_pdf STATIC support/pdf_inspect.cpp)
target_link_libraries(dyncomic_test_pdf PUBLIC dyncomic_test_data dyncomic::layout
                      PkgConfig::POPPLER_GLIB PkgConfig::CAIRO)

add_library(dyncomic_test_cli STATIC support/run_command.cpp)
target_compile_definitions(dyncomic_test_cli PUBLIC DYNCOMIC_EXE="$<TARGET_FILE:dyncomic>"
                           DYNCOMIC_FULL_EXE="$<TARGET_FILE:dyncomic-full>"
                           DYNCOMIC_FULL_FROM_BIN="${DYNCOMIC_FULL_FROM_BIN}")
target_link_libraries(dyncomic_test_cli PUBLIC dyncomic_test_data)
add_dependencies(dyncomic_test_cli dyncomic)

# dyncomic_test_suite(STAGE SOURCES... LIBS libs...): the test executable of
# one stage of src/ (tests/STAGE/, named STAGE_tests), linked to what it
# tests; its tests are registered one by one with CTest.
function(dyncomic_test_suite name)
  cmake_parse_arguments(SUITE "" "" "SOURCES;LIBS" ${ARGN})
  set(name ${name}_tests)
  add_executable(${name} ${SUITE_SOURCES})
  target_link_libraries(${name} PRIVATE ${SUITE_LIBS} dyncomic_test_data GTest::gtest_main
                        nlohmann_json::nlohmann_json)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
endfunction()

add_subdirectory(common)
add_subdirectory(page)
add_subdirectory(motion)
add_subdirectory(snapshot)
add_subdirectory(tree)
add_subdirectory(compose)
add_subdirectory(layout)
add_subdirectory(notes)
add_subdirectory(document)
add_subdirectory(catalog)
add_subdirectory(render)
add_subdirectory(explore)
add_subdirectory(cli)
add_subdirectory(browser)

# The one test of src/ as a whole: the order of its stages.
add_executable(stage_order_tests stage_order_test.cpp)
target_link_libraries(stage_order_tests PRIVATE dyncomic_test_data GTest::gtest_main)
gtest_discover_tests(stage_order_tests DISCOVERY_TIMEOUT 60)
