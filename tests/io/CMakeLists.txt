# The file formats: measurement files; robot descriptions (URDF import
# against hand-written models, bad files, export round trips).
kinsynth_test(test_io main.cpp measurement_file_test.cpp measurement_format_test.cpp)
target_link_libraries(test_io PRIVATE kinsynth_io kinsynth_parse)

kinsynth_test(test_robot_descriptions
  main.cpp
  urdf_import_test.cpp
  export_round_trip_test.cpp)
target_include_directories(test_robot_descriptions PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(test_robot_descriptions PRIVATE kinsynth_io kinsynth_analysis kinsynth_parse kinsynth_kinematics)

# End to end from the command line: a UR URDF through analyze, synthesize,
# identify and export --format urdf.
add_test(NAME cli_urdf_pipeline
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/urdf_pipeline.sh $<TARGET_FILE:kinsynth> ${PROJECT_SOURCE_DIR}/tests/data/urdf)

# The same pipeline with independent checks of its result: the reloaded
# URDF's forward kinematics, and the estimates against the simulated truth.
kinsynth_test(test_urdf_pipeline main.cpp urdf_pipeline_test.cpp ${PROJECT_SOURCE_DIR}/tests/support/shell_command.cpp)
target_include_directories(test_urdf_pipeline PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(test_urdf_pipeline PRIVATE kinsynth_io kinsynth_parse kinsynth_kinematics)
target_compile_definitions(test_urdf_pipeline PRIVATE
  KINSYNTH_TOOL="$<TARGET_FILE:kinsynth>"
  KINSYNTH_PIPELINE_SCRATCH_DIR="${CMAKE_CURRENT_BINARY_DIR}/urdf_pipeline")
add_dependencies(test_urdf_pipeline kinsynth)
