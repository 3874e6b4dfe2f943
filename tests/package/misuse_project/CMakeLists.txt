# Configured by add_model_errors_test with -DMISUSE=<case>: each case calls
# kinsynth_add_model() wrongly and must stop the configuration with a
# message naming the mistake. Nothing is ever built, so the generator is a
# stand-in imported target.
cmake_minimum_required(VERSION 3.22)
project(kinsynth_misuse LANGUAGES NONE)
include("${KINSYNTH_SOURCE_DIR}/cmake/KinsynthAddModel.cmake")

set(model "${KINSYNTH_SOURCE_DIR}/examples/robots/planar2r.kin")
if(NOT MISUSE STREQUAL "no_generator")
  add_executable(kinsynth::kinsynth IMPORTED)
  set_target_properties(kinsynth::kinsynth PROPERTIES IMPORTED_LOCATION "${CMAKE_COMMAND}")
endif()

if(MISUSE STREQUAL "unknown_measure")
  kinsynth_add_model(arm MODEL "${model}" MEASURE velocity)
elseif(MISUSE STREQUAL "missing_measure")
  kinsynth_add_model(arm MODEL "${model}")
elseif(MISUSE STREQUAL "missing_model_file")
  kinsynth_add_model(arm MODEL no_such_robot.kin MEASURE position)
elseif(MISUSE STREQUAL "name_not_identifier")
  kinsynth_add_model(arm MODEL "${model}" MEASURE position NAME planar-2r)
elseif(MISUSE STREQUAL "stem_not_identifier")
  kinsynth_add_model(arm MODEL planar-2r.kin MEASURE position)
elseif(MISUSE STREQUAL "unexpected_argument")
  kinsynth_add_model(arm MODEL "${model}" MEASURE position SPEED fast)
elseif(MISUSE STREQUAL "no_generator")
  kinsynth_add_model(arm MODEL "${model}" MEASURE position)
elseif(MISUSE STREQUAL "none")
  kinsynth_add_model(arm MODEL "${model}" MEASURE position)
else()
  message(FATAL_ERROR "unknown MISUSE '${MISUSE}'")
endif()
