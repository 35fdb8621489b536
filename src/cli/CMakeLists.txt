# The `dyncomic` command: one file per subcommand. Built at the top of the
# build tree (build/dyncomic).
add_executable(dyncomic
  main.cpp
  output.cpp
  request_errors.cpp
  motion_input.cpp
  option_values.cpp
  render_output.cpp
  info_command.cpp
  poses_command.cpp
  tree_command.cpp
  comic_command.cpp
  timebar_command.cpp
  demo_command.cpp)
target_link_libraries(dyncomic PRIVATE dyncomic::pipeline CLI11::CLI11 nlohmann_json::nlohmann_json)
set_target_properties(dyncomic PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
