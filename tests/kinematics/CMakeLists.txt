# Numeric kinematics: forward kinematics against closed forms written by
# hand, and the analytic Jacobians against central finite differences.
kinsynth_test(test_kinematics
  main.cpp
  dh_by_hand.cpp
  dh_forward_test.cpp
  planar_forward_test.cpp
  jacobian_test.cpp
  argument_checks_test.cpp
  ../support/random_model.cpp)
target_include_directories(test_kinematics PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(test_kinematics PRIVATE kinsynth_parse kinsynth_io kinsynth_kinematics)

# Its own program: it replaces the global allocation functions to count
# every heap allocation.
kinsynth_test(test_kinematics_allocations allocation_test.cpp ../support/malloc_counter.cpp)
target_include_directories(test_kinematics_allocations PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(test_kinematics_allocations PRIVATE kinsynth_parse kinsynth_kinematics)
