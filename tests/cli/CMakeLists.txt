# The `dyncomic` command run the way a user runs it: motion input, info,
# poses, tree, comic (plans and drawings), timebar, demo; errors and outputs.
dyncomic_test_suite(cli
  SOURCES
    motion_commands_test.cpp
    malformed_input_test.cpp
    output_test.cpp
    interruption_test.cpp
    hardening_test.cpp
    format_input_test.cpp
    tree_command_test.cpp
    comic_command_test.cpp
    explore_command_test.cpp
    render_commands_test.cpp
    packaging_test.cpp
    catalog_command_test.cpp
    storyboard_test.cpp
  LIBS dyncomic_test_cli dyncomic_test_pdf dyncomic::document PkgConfig::LIBZIP pugixml::pugixml)
