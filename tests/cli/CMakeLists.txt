# The command-line tool, run as a user runs it: exit codes, messages, and
# output checked against the library it is built from.
kinsynth_test(test_cli
  main.cpp
  tool_runner.cpp
  show_test.cpp
  fk_test.cpp
  command_errors_test.cpp
  bad_input_catalogue_test.cpp
  plan_test.cpp
  data_input_test.cpp
  json_reports_test.cpp
  ${PROJECT_SOURCE_DIR}/tests/support/shell_command.cpp)
target_include_directories(test_cli PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(test_cli PRIVATE kinsynth_parse kinsynth_io kinsynth_kinematics kinsynth_symbolic)
target_compile_definitions(test_cli PRIVATE
  KINSYNTH_TOOL="$<TARGET_FILE:kinsynth>"
  KINSYNTH_PROJECT_VERSION="${PROJECT_VERSION}"
  KINSYNTH_CLI_SCRATCH_DIR="${CMAKE_CURRENT_BINARY_DIR}/scratch")
add_dependencies(test_cli kinsynth)

# The command-line specification and its binding to the commands' fields.
kinsynth_test(test_command_line main.cpp command_spec_test.cpp)
target_link_libraries(test_command_line PRIVATE kinsynth_cli)
