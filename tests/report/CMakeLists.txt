# The reports: the JSON writer; the HTML reports rendered by headless
# Chromium (Debian's chromium).
kinsynth_test(test_report main.cpp json_writer_test.cpp)
target_link_libraries(test_report PRIVATE kinsynth_report)
add_test(NAME report_render
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/report_render.sh $<TARGET_FILE:kinsynth>
                 ${CMAKE_CURRENT_BINARY_DIR}/report-screenshot.png)
