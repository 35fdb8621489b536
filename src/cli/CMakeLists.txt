# The `dyncomic` command: one file per subcommand. Built at the top of the
# build tree (build/dyncomic).
add_executable(dyncomic
  main.cpp
  output.cpp
  request_errors.cpp
  data_folders.cpp
  motion_input.cpp
  option_values.cpp
  render_output.cpp
  info_command.cpp
  poses_command.cpp
  tree_command.cpp
  comic_command.cpp
  timebar_command.cpp
  demo_command.cpp
  catalog_command.cpp
  explore_command.cpp)
target_link_libraries(dyncomic PRIVATE dyncomic::pipeline CLI11::CLI11 nlohmann_json::nlohmann_json)
# Every command file includes CLI11, whose inline code each compiles again:
# option parsing needs no -O3, and at -O1 the command's own files build in
# 60% of the time (61 s of CPU instead of 100 s; the pipeline it calls
# stays optimised).
target_compile_options(dyncomic PRIVATE $<$<CONFIG:Release>:-O1>)
set_target_properties(dyncomic PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# Where the command looks for its data (cli/data_folders.h): ../share/dyncomic
# beside an installed copy (the data folder relative to the binary folder),
# and, only when it runs from its build tree, the source tree it was built
# from. The library knows neither.
file(RELATIVE_PATH DYNCOMIC_DATA_FROM_BIN
     ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_DATADIR}/dyncomic)
target_compile_definitions(dyncomic PRIVATE
  DYNCOMIC_INSTALLED_DATA="${DYNCOMIC_DATA_FROM_BIN}"
  DYNCOMIC_BUILD_DIR="${PROJECT_BINARY_DIR}"
  DYNCOMIC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
install(TARGETS dyncomic RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
