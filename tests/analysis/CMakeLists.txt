# The identifiability analysis: complete model, aggregated Jacobian, rank
# decision, classification, relations, closed forms and the report.
kinsynth_test(test_analysis
  main.cpp
  analysis_fixtures.cpp
  measurement_test.cpp
  complete_model_test.cpp
  aggregated_jacobian_test.cpp
  rank_test.cpp
  closed_form_test.cpp
  constant_rotation_test.cpp
  classification_test.cpp
  reference_ranks_test.cpp
  random_arms_test.cpp
  seeded_random_test.cpp
  ../support/random_model.cpp)
target_include_directories(test_analysis PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(test_analysis PRIVATE kinsynth_analysis kinsynth_parse fmt::fmt)

# kinsynth analyze / complete as a user runs them.
kinsynth_test(test_analysis_cli
  main.cpp
  analyze_command_test.cpp
  ${PROJECT_SOURCE_DIR}/tests/support/shell_command.cpp)
target_include_directories(test_analysis_cli PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(test_analysis_cli PRIVATE
  KINSYNTH_TOOL="$<TARGET_FILE:kinsynth>"
  KINSYNTH_ANALYSIS_SCRATCH_DIR="${CMAKE_CURRENT_BINARY_DIR}/scratch")
add_dependencies(test_analysis_cli kinsynth)
