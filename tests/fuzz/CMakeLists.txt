# libFuzzer targets for the input readers. Built only in a build folder of
# their own, configured with clang and -DKINSYNTH_BUILD_FUZZERS=ON, where the
# libraries carry -fsanitize=fuzzer-no-link,address,undefined (.ci/fuzz).
set(kinsynth_fuzzers fuzz_model_parser fuzz_round_trip fuzz_measurements fuzz_urdf_reader)
foreach(fuzzer IN LISTS kinsynth_fuzzers)
  add_executable(${fuzzer} ${fuzzer}.cpp)
  target_link_options(${fuzzer} PRIVATE -fsanitize=fuzzer)
  kinsynth_warnings(${fuzzer})
endforeach()
target_link_libraries(fuzz_model_parser PRIVATE kinsynth_parse)
target_link_libraries(fuzz_round_trip PRIVATE kinsynth_io kinsynth_parse)
target_link_libraries(fuzz_measurements PRIVATE kinsynth_io kinsynth_parse)
target_link_libraries(fuzz_urdf_reader PRIVATE kinsynth_io kinsynth_kinematics)
add_custom_target(fuzzers DEPENDS ${kinsynth_fuzzers})
