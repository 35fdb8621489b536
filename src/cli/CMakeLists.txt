# The command line: one file per subcommand, built into two executables at
# the top of the build tree (cli/hand_over.h): dyncomic-full, every command,
# and dyncomic, which runs info, poses and tree itself and hands the rest to
# dyncomic-full, so that those start without loading Assimp and the
# rendering libraries.

# What both hold: the reading commands and the command line's common parts.
add_library(dyncomic_cli_common OBJECT
  output.cpp
  request_errors.cpp
  motion_input.cpp
  option_values.cpp
  info_command.cpp
  poses_command.cpp
  tree_command.cpp)
target_link_libraries(dyncomic_cli_common PUBLIC dyncomic::pipeline CLI11::CLI11
                      nlohmann_json::nlohmann_json)

# Where each looks for its data (cli/data_folders.h): ../share/dyncomic
# beside an installed copy (the data folder relative to its own folder), and,
# only when it runs from its build tree, the source tree it was built from.
# The library knows neither.
function(dyncomic_executable target installed_dir)
  file(RELATIVE_PATH data_from_exe ${installed_dir} ${CMAKE_INSTALL_FULL_DATADIR}/dyncomic)
  target_sources(${target} PRIVATE main.cpp data_folders.cpp)
  target_link_libraries(${target} PRIVATE dyncomic_cli_common)
  target_compile_definitions(${target} PRIVATE
    DYNCOMIC_INSTALLED_DATA="${data_from_exe}"
    DYNCOMIC_BUILD_DIR="${PROJECT_BINARY_DIR}"
    DYNCOMIC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
endfunction()

add_executable(dyncomic-full
  render_output.cpp
  comic_command.cpp
  timebar_command.cpp
  demo_command.cpp
  catalog_command.cpp
  explore_command.cpp)
dyncomic_executable(dyncomic-full ${CMAKE_INSTALL_PREFIX}/${DYNCOMIC_FULL_DIR})

add_executable(dyncomic hand_over.cpp)
dyncomic_executable(dyncomic ${CMAKE_INSTALL_FULL_BINDIR})
target_compile_definitions(dyncomic PRIVATE DYNCOMIC_FRONT=1
                           DYNCOMIC_FULL_FROM_BIN="${DYNCOMIC_FULL_FROM_BIN}")
# Only the shared libraries the front's code calls are loaded: the pipeline
# target names them all.
target_link_options(dyncomic PRIVATE LINKER:--as-needed)
# Building the command builds both.
add_dependencies(dyncomic dyncomic-full)

# Every command file includes CLI11, whose inline code each compiles again:
# option parsing needs no -O3, and at -O1 the command's own files build in
# 60% of the time (61 s of CPU instead of 100 s; the pipeline it calls
# stays optimised).
foreach(target dyncomic_cli_common dyncomic-full dyncomic)
  target_compile_options(${target} PRIVATE $<$<CONFIG:Release>:-O1>)
endforeach()

install(TARGETS dyncomic RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
install(TARGETS dyncomic-full RUNTIME DESTINATION ${DYNCOMIC_FULL_DIR} COMPONENT runtime)
