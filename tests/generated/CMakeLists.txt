# generated/ must be what the current generator writes, the generator must
# write the same bytes on every run, and the checked-in headers must work.
kinsynth_test(generated_code_test
  generated_up_to_date_test.cpp
  generation_deterministic_test.cpp
  checked_in_headers_test.cpp
  rotation_vector_agreement_test.cpp
  main.cpp
  ${PROJECT_SOURCE_DIR}/tests/support/shell_command.cpp)
target_include_directories(generated_code_test PRIVATE ${PROJECT_SOURCE_DIR}/tests ${PROJECT_SOURCE_DIR}/generated)
target_link_libraries(generated_code_test PRIVATE kinsynth_parse kinsynth_kinematics kinsynth::runtime kinsynth::generated_support)
target_compile_definitions(generated_code_test PRIVATE
  KINSYNTH_EXECUTABLE="$<TARGET_FILE:kinsynth>"
  KINSYNTH_CMAKE_COMMAND="${CMAKE_COMMAND}"
  KINSYNTH_REGENERATE_SCRIPT="${KINSYNTH_REGENERATE_SCRIPT}"
  KINSYNTH_BUILD_DIR="${PROJECT_BINARY_DIR}"
  KINSYNTH_SCRATCH_DIR="${CMAKE_CURRENT_BINARY_DIR}/scratch")
add_dependencies(generated_code_test kinsynth)
