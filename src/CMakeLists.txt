# The pipeline: one static library per stage (one folder each), so the
# dependency direction is enforced by the build:
#   common ← motion ← snapshot ← tree ← compose ← layout ← render ← cli
#   common ← page (lengths, page geometry) ← compose, layout
# `dyncomic::pipeline` is all of them together.

# Every header is included under the project's prefix, as an installed copy
# is: #include "dyncomic/motion/poses.h". In the build tree that prefix is a
# link to this folder, so the sources need no copying.
set(DYNCOMIC_BUILD_INCLUDE_DIR ${PROJECT_BINARY_DIR}/include)
file(MAKE_DIRECTORY ${DYNCOMIC_BUILD_INCLUDE_DIR})
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR} ${DYNCOMIC_BUILD_INCLUDE_DIR}/dyncomic SYMBOLIC)

# dyncomic_stage(NAME SOURCES... [DEPENDS stages...] [PRIVATE_LIBS libs...])
function(dyncomic_stage name)
  cmake_parse_arguments(STAGE "" "" "SOURCES;DEPENDS;PRIVATE_LIBS" ${ARGN})
  add_library(dyncomic_${name} STATIC ${STAGE_SOURCES})
  add_library(dyncomic::${name} ALIAS dyncomic_${name})
  target_include_directories(dyncomic_${name} PUBLIC $<BUILD_INTERFACE:${DYNCOMIC_BUILD_INCLUDE_DIR}>)
  target_link_libraries(dyncomic_${name} PUBLIC ${STAGE_DEPENDS} PRIVATE ${STAGE_PRIVATE_LIBS})
endfunction()

add_subdirectory(common)
add_subdirectory(page)
add_subdirectory(motion)
add_subdirectory(snapshot)
add_subdirectory(tree)
add_subdirectory(compose)
add_subdirectory(layout)
add_subdirectory(document)
add_subdirectory(render)

add_library(dyncomic_pipeline INTERFACE)
add_library(dyncomic::pipeline ALIAS dyncomic_pipeline)
target_link_libraries(dyncomic_pipeline INTERFACE
  dyncomic::common dyncomic::page dyncomic::motion dyncomic::snapshot dyncomic::tree
  dyncomic::compose dyncomic::layout dyncomic::document dyncomic::render)

add_subdirectory(cli)
