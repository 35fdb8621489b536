# The explorer and catalog pages in headless Chromium (explorer_test.mjs,
# catalog_test.mjs): registered with
# CTest when node is installed; it says SKIP and CTest reports it skipped
# when Chromium, the npm packages (npm ci here) or ../shared are absent.
# Not in the sanitizer build: the page's script is no C++ (the command it
# runs is under the sanitizers in the cli tests), and an instrumented
# command building every tree again would not keep the fixed time.
if(DYNCOMIC_SANITIZERS)
  return()
endif()
find_program(DYNCOMIC_NODE node)
if(NOT DYNCOMIC_NODE)
  message(STATUS "browser tests: no node, not registered")
  return()
endif()
add_test(NAME browser.explorer
  COMMAND ${DYNCOMIC_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/explorer_test.mjs
          $<TARGET_FILE:dyncomic> ${DYNCOMIC_SHARED_DATA} ${PROJECT_SOURCE_DIR}/examples/walk_and_wave.bvh
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
# A fixed, short time: the page of three motions, every length of each.
set_tests_properties(browser.explorer PROPERTIES TIMEOUT 120 SKIP_REGULAR_EXPRESSION "SKIP:")
add_test(NAME browser.catalog
  COMMAND ${DYNCOMIC_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/catalog_test.mjs
          $<TARGET_FILE:dyncomic> ${DYNCOMIC_SHARED_DATA}
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
# A fixed, short time: six motions' trees, about thirty `comic --panels k`.
set_tests_properties(browser.catalog PROPERTIES TIMEOUT 180 SKIP_REGULAR_EXPRESSION "SKIP:")
# Both pages in Firefox ESR (firefox_smoke.mjs): a screenshot of each from
# file://, the comic drawn; skipped without firefox-esr.
add_test(NAME browser.firefox
  COMMAND ${DYNCOMIC_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/firefox_smoke.mjs
          $<TARGET_FILE:dyncomic> ${PROJECT_SOURCE_DIR}/examples/walk_and_wave.bvh
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(browser.firefox PROPERTIES TIMEOUT 300 SKIP_REGULAR_EXPRESSION "SKIP:")
