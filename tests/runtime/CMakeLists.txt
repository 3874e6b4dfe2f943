# runtime/: identification on top of a generated model's Kinematics struct,
# tested with the planar arm written by hand in closed form.

kinsynth_test(test_runtime
  main.cpp
  closed_form_fixture_test.cpp
  identification_test.cpp
  covariance_test.cpp
  robust_loss_test.cpp
  so3_test.cpp
  pose_inverse_test.cpp
  dense_factorisations_test.cpp)
target_link_libraries(test_runtime PRIVATE kinsynth::runtime)

# Its own program: it replaces the global allocation functions and makes
# Eigen report every heap allocation.
# Also on the checked-in generated PUMA-560 header, which takes the batch path.
kinsynth_test(test_runtime_allocations allocation_test.cpp allocation_counter.cpp)
target_include_directories(test_runtime_allocations PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(test_runtime_allocations PRIVATE kinsynth::runtime)

# The same on code written by `kinsynth generate` at build time.
if(COMMAND kinsynth_add_model)
  kinsynth_add_model(runtime_paper_reduced_model
    MODEL ${CMAKE_CURRENT_SOURCE_DIR}/paper_reduced_model.kin MEASURE pose AS_WRITTEN NAME paper_reduced)
  kinsynth_add_model(runtime_planar2r_model
    MODEL ${PROJECT_SOURCE_DIR}/examples/robots/planar2r.kin MEASURE position AS_WRITTEN NAME planar2r_position)
  kinsynth_add_model(runtime_puma560_model
    MODEL ${PROJECT_SOURCE_DIR}/examples/robots/puma560.kin MEASURE position NAME puma560_position)
  kinsynth_add_model(runtime_ur5_relative_model
    MODEL ${PROJECT_SOURCE_DIR}/examples/robots/ur5.kin MEASURE relative-pose NAME ur5_relative_pose)
  kinsynth_test(test_runtime_generated main.cpp generated_model_identification_test.cpp three_way_agreement_test.cpp
    batch_normal_equations_test.cpp measuring_frame_test.cpp ${PROJECT_SOURCE_DIR}/tests/support/shell_command.cpp)
  # tests/ for the support code, the top level for the checked-in generated/ headers.
  target_include_directories(test_runtime_generated PRIVATE ${PROJECT_SOURCE_DIR}/tests ${PROJECT_SOURCE_DIR})
  target_link_libraries(test_runtime_generated PRIVATE
    kinsynth::runtime runtime_paper_reduced_model runtime_planar2r_model runtime_puma560_model runtime_ur5_relative_model
    kinsynth_estimation kinsynth_synthesis kinsynth_analysis kinsynth_io kinsynth_parse)
  target_compile_definitions(test_runtime_generated PRIVATE
    KINSYNTH_TOOL="$<TARGET_FILE:kinsynth>"
    KINSYNTH_THREE_WAY_SCRATCH_DIR="${CMAKE_CURRENT_BINARY_DIR}/three_way")
  add_dependencies(test_runtime_generated kinsynth)
endif()
