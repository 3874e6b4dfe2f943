# kinsynth_report: the text and JSON reports of the analysis and the
# synthesis, the model and pose descriptions of the commands, and the JSON
# writer they share. The algorithm stages never include it.
add_library(kinsynth_report STATIC
  json_writer.cpp
  analysis_text.cpp
  analysis_json.cpp
  describe.cpp
  synthesis_report.cpp
  gnuplot.cpp
  html_report.cpp
  analysis_html.cpp
  calibration_text.cpp
  calibration_json.cpp
  validation_json.cpp
  plan_json.cpp
  fk_json.cpp
  axes_json.cpp
  derive_json.cpp
  study_json.cpp)
target_link_libraries(kinsynth_report PUBLIC kinsynth_analysis kinsynth_synthesis kinsynth_estimation PRIVATE kinsynth_io kinsynth_symbolic fmt::fmt)
kinsynth_warnings(kinsynth_report)
