kinsynth_test(synthesis_test
  main.cpp
  paper_planar_arm_test.cpp
  paper_one_link_test.cpp
  reference_robots_test.cpp
  column_selection_test.cpp
  column_strategy_test.cpp
  oblique_axes_test.cpp
  rules_gaps_test.cpp
  synthesize_command_test.cpp
  ${PROJECT_SOURCE_DIR}/tests/support/shell_command.cpp)
target_include_directories(synthesis_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(synthesis_test PRIVATE kinsynth_synthesis kinsynth_parse kinsynth_io)
target_compile_definitions(synthesis_test PRIVATE
  KINSYNTH_TOOL="$<TARGET_FILE:kinsynth>"
  KINSYNTH_SCRATCH_DIR="${CMAKE_CURRENT_BINARY_DIR}/scratch")
add_dependencies(synthesis_test kinsynth)
