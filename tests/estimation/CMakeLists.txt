kinsynth_test(test_estimation main.cpp axis_identification_test.cpp experiment_design_test.cpp
              least_squares_test.cpp plan_comparison_test.cpp
              axis_experiment_test.cpp estimate_uncertainty_test.cpp pose_selection_test.cpp
              studies_test.cpp weighted_fit_test.cpp camera_view_test.cpp)
target_link_libraries(test_estimation PRIVATE kinsynth_estimation kinsynth_synthesis kinsynth_parse)
add_test(NAME cli_calibration_pipeline
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/calibration_pipeline.sh $<TARGET_FILE:kinsynth> ${PROJECT_SOURCE_DIR}/examples/robots)
# Relative rigs and the honesty of the stop rule, on synthesised models.
kinsynth_test(test_calibration main.cpp calibration_test.cpp robust_calibration_test.cpp)
target_link_libraries(test_calibration PRIVATE kinsynth_estimation kinsynth_synthesis kinsynth_parse fmt::fmt)
add_test(NAME cli_robust_pipeline
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/robust_pipeline.sh $<TARGET_FILE:kinsynth> ${PROJECT_SOURCE_DIR}/examples/robots)
# docs/rig-walkthrough.md: a UR10-type arm and a tracker at an unknown place.
add_test(NAME cli_rig_walkthrough
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/rig_walkthrough.sh $<TARGET_FILE:kinsynth> ${PROJECT_SOURCE_DIR}/examples/rig/ur10.kin)
