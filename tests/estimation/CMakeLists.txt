kinsynth_test(test_estimation main.cpp axis_identification_test.cpp experiment_design_test.cpp
              least_squares_test.cpp plan_comparison_test.cpp
              axis_experiment_test.cpp estimate_uncertainty_test.cpp pose_selection_test.cpp
              studies_test.cpp)
target_link_libraries(test_estimation PRIVATE kinsynth_estimation kinsynth_synthesis kinsynth_parse)
add_test(NAME cli_calibration_pipeline
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/calibration_pipeline.sh $<TARGET_FILE:kinsynth> ${PROJECT_SOURCE_DIR}/examples/robots)
