# The `dyncomic` command run the way a user runs it (motion input, info, poses).
dyncomic_test_suite(cli_tests
  SOURCES motion_commands_test.cpp malformed_input_test.cpp output_test.cpp format_input_test.cpp
  LIBS dyncomic_test_cli dyncomic::snapshot PkgConfig::LIBZIP)
target_include_directories(cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
