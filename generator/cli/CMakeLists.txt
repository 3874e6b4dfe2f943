find_package(CLI11 REQUIRED)
find_package(yaml-cpp REQUIRED)

add_library(kinsynth_cli STATIC
  command_spec.cpp
  command_builder.cpp
  model_argument.cpp
  placement_text.cpp
  measurement_kind.cpp
  validation_report.cpp
  validation_html.cpp
  cmd_validate.cpp
  quantity_list.cpp
  data_options.cpp
  cmd_show.cpp
  cmd_fk.cpp
  cmd_analyze.cpp
  cmd_plan.cpp
  plan_poses.cpp
  plan_report.cpp
  cmd_derive.cpp
  cmd_study.cpp
  identify_report.cpp
  cmd_simulate.cpp
  cmd_identify_axes.cpp
  cmd_identify.cpp
  option_values.cpp
  rig_options.cpp
  output_file.cpp
  loss_options.cpp
  cmd_synthesize.cpp
  cmd_generate.cpp
  cmd_demo.cpp
  cmd_export.cpp
  commands.cpp)
# The reference robots are compiled in, so `kinsynth demo` and
# `kinsynth show puma560` work without the model files at hand.
set(KINSYNTH_BUILTIN_ROBOTS planar2r scara puma560 stanford arm7)
list(TRANSFORM KINSYNTH_BUILTIN_ROBOTS REPLACE "(.+)" "${PROJECT_SOURCE_DIR}/examples/robots/\\1.kin"
     OUTPUT_VARIABLE builtin_robot_files)
kinsynth_embed_text_files(kinsynth_cli builtin_robots.cpp.in kin NAME_WE ${builtin_robot_files})
# Every command's description, options and their help, read at start-up.
kinsynth_embed_text_files(kinsynth_cli command_line_text.cpp.in yaml NAME ${CMAKE_CURRENT_SOURCE_DIR}/command_line.yaml)

target_include_directories(kinsynth_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(kinsynth_cli PUBLIC kinsynth_parse kinsynth_io kinsynth_report kinsynth_kinematics kinsynth_analysis kinsynth_synthesis kinsynth_estimation kinsynth_symbolic kinsynth_codegen CLI11::CLI11 fmt::fmt
                      PRIVATE yaml-cpp)
kinsynth_warnings(kinsynth_cli)

configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/include/cli/version.hpp @ONLY)
add_executable(kinsynth main.cpp)
target_include_directories(kinsynth PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/include)
target_link_libraries(kinsynth PRIVATE kinsynth_cli)
kinsynth_warnings(kinsynth)
# Installed, with the package configuration, by cmake/KinsynthPackage.cmake.
