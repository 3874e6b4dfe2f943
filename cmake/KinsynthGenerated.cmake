# generated/ holds the generator's output for the reference robots, checked
# in for users who do not want the generator in their build.
# `update-generated` rewrites it from the current generator; the test in
# tests/generated fails when it is stale.
set(KINSYNTH_REGENERATE_SCRIPT "${PROJECT_SOURCE_DIR}/cmake/regenerate_reference_models.cmake")

add_custom_target(update-generated
  COMMAND "${CMAKE_COMMAND}"
          -DKINSYNTH=$<TARGET_FILE:kinsynth>
          -DROBOTS_DIR=${PROJECT_SOURCE_DIR}/examples/robots
          -DOUT_DIR=${PROJECT_SOURCE_DIR}/generated
          -P "${KINSYNTH_REGENERATE_SCRIPT}"
  DEPENDS kinsynth
  COMMENT "Regenerating generated/ for the reference robots"
  VERBATIM)
