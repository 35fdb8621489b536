# The pipeline: one static library per stage (one folder each), so the
# dependency direction is enforced by the build:
#   common ← motion ← snapshot ← tree ← compose ← layout ← render ← cli
#   common ← page (lengths, page geometry) ← compose, layout
#   document ← catalog (a library as one book) ← cli
# `dyncomic::pipeline` is all of them together.

# Every header is included under the project's prefix, as an installed copy
# is: #include "dyncomic/motion/poses.h". In the build tree that prefix is a
# link to this folder, so the sources need no copying.
set(DYNCOMIC_BUILD_INCLUDE_DIR ${PROJECT_BINARY_DIR}/include)
file(MAKE_DIRECTORY ${DYNCOMIC_BUILD_INCLUDE_DIR})
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR} ${DYNCOMIC_BUILD_INCLUDE_DIR}/dyncomic SYMBOLIC)

# dyncomic_stage(NAME SOURCES... [DEPENDS stages and libraries its headers use...]
#                [PRIVATE_LIBS libraries...] [HEADER_LIBS header-only libraries...])
# A static library dyncomic_NAME (dyncomic::NAME) whose headers are
# installed as <dyncomic/NAME/...>. PRIVATE_LIBS are linked by whoever links
# the stage (it is static), so the installed package finds them too;
# HEADER_LIBS (fast_float, nlohmann-json, xtensor) are only needed to build it.
set(DYNCOMIC_STAGES "" CACHE INTERNAL "")
function(dyncomic_stage name)
  cmake_parse_arguments(STAGE "" "" "SOURCES;DEPENDS;PRIVATE_LIBS;HEADER_LIBS" ${ARGN})
  add_library(dyncomic_${name} STATIC ${STAGE_SOURCES})
  add_library(dyncomic::${name} ALIAS dyncomic_${name})
  set_target_properties(dyncomic_${name} PROPERTIES EXPORT_NAME ${name})
  target_include_directories(dyncomic_${name} PUBLIC
    $<BUILD_INTERFACE:${DYNCOMIC_BUILD_INCLUDE_DIR}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  set(header_libs)
  foreach(lib IN LISTS STAGE_HEADER_LIBS)
    list(APPEND header_libs $<BUILD_INTERFACE:${lib}>)
  endforeach()
  target_link_libraries(dyncomic_${name} PUBLIC ${STAGE_DEPENDS}
                        PRIVATE ${STAGE_PRIVATE_LIBS} ${header_libs})
  install(TARGETS dyncomic_${name} EXPORT dyncomicTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT development)
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/dyncomic/${name}
          COMPONENT development FILES_MATCHING PATTERN "*.h")
  set(DYNCOMIC_STAGES ${DYNCOMIC_STAGES} ${name} CACHE INTERNAL "")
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

add_library(dyncomic_pipeline INTERFACE)
add_library(dyncomic::pipeline ALIAS dyncomic_pipeline)
set_target_properties(dyncomic_pipeline PROPERTIES EXPORT_NAME pipeline)
install(TARGETS dyncomic_pipeline EXPORT dyncomicTargets COMPONENT development)
target_link_libraries(dyncomic_pipeline INTERFACE
  dyncomic::common dyncomic::page dyncomic::motion dyncomic::snapshot dyncomic::tree
  dyncomic::compose dyncomic::layout dyncomic::notes dyncomic::document dyncomic::catalog dyncomic::render
  dyncomic::explore)

add_subdirectory(cli)
