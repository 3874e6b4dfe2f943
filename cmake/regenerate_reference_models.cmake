# cmake -DKINSYNTH=<kinsynth> -DROBOTS_DIR=<examples/robots> -DOUT_DIR=<dir>
#       -P regenerate_reference_models.cmake
#
# Writes <robot>_<measure>.hpp for every reference robot and measurement
# type into OUT_DIR, removing generated headers that are no longer produced.
# The single list of what generated/ holds: the update-generated target and
# the staleness test both run this script.
cmake_minimum_required(VERSION 3.22)

set(reference_robots planar2r scara puma560 stanford arm7)
set(measurements position pose)

foreach(required KINSYNTH ROBOTS_DIR OUT_DIR)
  if(NOT DEFINED ${required})
    message(FATAL_ERROR "regenerate_reference_models.cmake: -D${required}=... is required")
  endif()
endforeach()

file(MAKE_DIRECTORY "${OUT_DIR}")
# A robot dropped from the list must not leave a stale header behind.
file(GLOB previous_headers "${OUT_DIR}/*.hpp")
if(previous_headers)
  file(REMOVE ${previous_headers})
endif()

foreach(robot IN LISTS reference_robots)
  foreach(measure IN LISTS measurements)
    # Run from the robots directory with a bare file name, so that whatever
    # the generator records about its input does not depend on where the
    # checkout lives.
    execute_process(
      COMMAND "${KINSYNTH}" generate ${robot}.kin --measure ${measure}
              --name ${robot}_${measure} --out "${OUT_DIR}"
      WORKING_DIRECTORY "${ROBOTS_DIR}"
      RESULT_VARIABLE result)
    if(NOT result EQUAL 0)
      message(FATAL_ERROR "kinsynth generate failed for ${robot} (${measure}): ${result}")
    endif()
  endforeach()
endforeach()
