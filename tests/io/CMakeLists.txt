# The file formats: measurement files.
kinsynth_test(test_io main.cpp measurement_file_test.cpp)
target_link_libraries(test_io PRIVATE kinsynth_io kinsynth_parse)
