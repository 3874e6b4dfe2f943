add_library(kinsynth_estimation STATIC axis_identification.cpp point_registration.cpp calibration.cpp validation.cpp experiment_design.cpp design_criterion.cpp pose_selection.cpp plan_quality.cpp studies.cpp least_squares.cpp pose_inversion.cpp robust_scale.cpp weight_balance.cpp pose_residuals.cpp parameter_correlation.cpp plan_comparison.cpp simulation.cpp estimate_uncertainty.cpp axis_radius.cpp axis_experiment.cpp)
target_link_libraries(kinsynth_estimation PUBLIC kinsynth_kinematics kinsynth_analysis kinsynth::runtime PRIVATE fmt::fmt)
kinsynth_warnings(kinsynth_estimation)
