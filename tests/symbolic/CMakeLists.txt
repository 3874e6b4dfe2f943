# kinsynth_symbolic: symbolic kinematics evaluated numerically equals the
# numeric kinematics; symbolic derivatives (tests/support/chain_derivative,
# a test reference) equal the analytic Jacobians; a large model stays small.
kinsynth_test(test_symbolic
  main.cpp
  test_models.cpp
  symbolic_equals_numeric_test.cpp
  symbolic_derivative_test.cpp
  tractability_test.cpp
  information_matrix_test.cpp
  ${PROJECT_SOURCE_DIR}/tests/support/random_model.cpp
  ${PROJECT_SOURCE_DIR}/tests/support/chain_derivative.cpp
  ${PROJECT_SOURCE_DIR}/tests/support/numeric_evaluation.cpp)
target_include_directories(test_symbolic PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(test_symbolic PRIVATE kinsynth_symbolic kinsynth_kinematics kinsynth_parse)
