# The reports: the JSON writer.
kinsynth_test(test_report main.cpp json_writer_test.cpp)
target_link_libraries(test_report PRIVATE kinsynth_report)
