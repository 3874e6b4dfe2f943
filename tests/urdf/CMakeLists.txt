# Robot descriptions: URDF import against hand-written models, bad files,
# export round trips.
kinsynth_test(test_urdf
  main.cpp
  urdf_import_test.cpp
  export_round_trip_test.cpp)
target_include_directories(test_urdf PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(test_urdf PRIVATE kinsynth_urdf kinsynth_analysis kinsynth_parse kinsynth_kinematics)

add_test(NAME cli_urdf_pipeline
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/urdf_pipeline.sh $<TARGET_FILE:kinsynth> ${PROJECT_SOURCE_DIR}/tests/data/urdf)
