# Numeric kinematics: forward kinematics against closed forms written by
# hand, and the analytic Jacobians against central finite differences.
kinsynth_test(test_kinematics
  main.cpp
  dh_by_hand.cpp
  dh_forward_test.cpp
  planar_forward_test.cpp
  jacobian_test.cpp
  ../support/random_model.cpp)
target_include_directories(test_kinematics PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(test_kinematics PRIVATE kinsynth_parse kinsynth_io kinsynth_kinematics)
