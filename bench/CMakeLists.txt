# Benchmarks (Google Benchmark); each reports ratios against a baseline
# measured in the same run.

# bench_puma560: generated code vs KDL, the generic chain and finite differences.
# Forward kinematics and the joint Jacobian use the DH model (the one KDL
# builds too), with its parameters free and with all of them fixed at
# nominal (puma560_nominal.kin); the identification Jacobian uses the reduced
# position model that `kinsynth synthesize` makes of it, generated at build
# time as well.
set(bench_puma560_model_file "${PROJECT_SOURCE_DIR}/examples/robots/puma560.kin")
set(puma560_reduced_model "${CMAKE_CURRENT_BINARY_DIR}/puma560_reduced_position.kin")
add_custom_command(
  OUTPUT "${puma560_reduced_model}"
  # Through a temporary file, so a failed synthesis leaves no output that a
  # later build would take as up to date.
  COMMAND kinsynth::kinsynth synthesize "${bench_puma560_model_file}" --measure position > "${puma560_reduced_model}.tmp"
  COMMAND "${CMAKE_COMMAND}" -E rename "${puma560_reduced_model}.tmp" "${puma560_reduced_model}"
  DEPENDS "${bench_puma560_model_file}" kinsynth::kinsynth
  COMMENT "kinsynth: synthesizing the PUMA-560's reduced position model"
  VERBATIM)
# AS_WRITTEN: each header is the model file's own, so the baselines, which
# load the same files, compute exactly the same quantities.
kinsynth_add_model(bench_puma560_dh_model
  MODEL "${bench_puma560_model_file}" MEASURE position AS_WRITTEN NAME puma560_dh_position)
kinsynth_add_model(bench_puma560_nominal_model
  MODEL puma560_nominal.kin MEASURE position AS_WRITTEN NAME puma560_nominal_position)
kinsynth_add_model(bench_puma560_reduced_model
  MODEL "${puma560_reduced_model}" MEASURE position AS_WRITTEN NAME puma560_reduced_position)

# The -march every bench program reports it was compiled for.
set_property(SOURCE ratio_reporter.cpp APPEND PROPERTY COMPILE_DEFINITIONS KINSYNTH_BENCH_MARCH="${KINSYNTH_ARCH}")

find_package(orocos_kdl QUIET)
set(bench_puma560_sources
  puma560_bench_main.cpp puma560_inputs.cpp ratio_reporter.cpp generic_benchmarks.cpp generated_benchmarks.cpp
  lean_chain.cpp lean_benchmarks.cpp floor_benchmarks.cpp floor_batch_benchmarks.cpp)
# The floor's scalar costs are those of one-pose code: no auto-vectorisation
# of the timing loops there.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(floor_benchmarks.cpp PROPERTIES COMPILE_OPTIONS "-fno-tree-vectorize")
elseif(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  set_source_files_properties(floor_benchmarks.cpp PROPERTIES COMPILE_OPTIONS "-fno-vectorize;-fno-slp-vectorize")
endif()
if(orocos_kdl_FOUND)
  list(APPEND bench_puma560_sources kdl_benchmarks.cpp kdl_puma560.cpp kdl_reduced_chain.cpp)
else()
  message(STATUS "Orocos KDL not found: bench_puma560 runs without the KDL baseline")
  list(APPEND bench_puma560_sources kdl_unavailable.cpp)
endif()
add_executable(bench_puma560 ${bench_puma560_sources})
target_link_libraries(bench_puma560 PRIVATE
  bench_puma560_dh_model bench_puma560_nominal_model bench_puma560_reduced_model kinsynth_parse kinsynth_kinematics
  kinsynth::generated_support benchmark::benchmark)
target_compile_definitions(bench_puma560 PRIVATE
  KINSYNTH_PUMA560_MODEL="${bench_puma560_model_file}"
  KINSYNTH_PUMA560_REDUCED_MODEL="${puma560_reduced_model}")
if(orocos_kdl_FOUND)
  target_include_directories(bench_puma560 PRIVATE ${orocos_kdl_INCLUDE_DIRS})
  target_link_libraries(bench_puma560 PRIVATE ${orocos_kdl_LIBRARIES})
endif()
kinsynth_warnings(bench_puma560)
# Not a measurement: a minimal run only keeps the program from rotting
# (it still checks every implementation against the generic chain first).
if(KINSYNTH_BUILD_TESTS)
  add_test(NAME bench_puma560_smoke COMMAND bench_puma560 --benchmark_min_time=0.001)
endif()

# bench_analysis: the identifiability analysis of a 48-parameter complete
# model over 500 configurations against its 100 ms budget.
add_executable(bench_analysis analysis_bench.cpp ratio_reporter.cpp)
target_link_libraries(bench_analysis PRIVATE kinsynth_analysis kinsynth_parse benchmark::benchmark)
target_compile_definitions(bench_analysis PRIVATE
  KINSYNTH_PUMA560_MODEL="${PROJECT_SOURCE_DIR}/examples/robots/puma560.kin")
kinsynth_warnings(bench_analysis)
if(KINSYNTH_BUILD_TESTS)
  add_test(NAME bench_analysis_smoke COMMAND bench_analysis --benchmark_min_time=0.001)
endif()

# bench_synthesis: reduced models by rules and by columns, with their rank
# proofs, for the PUMA-560 and the 7-axis arm, against a 500 ms budget.
add_executable(bench_synthesis synthesis_bench.cpp ratio_reporter.cpp)
target_link_libraries(bench_synthesis PRIVATE kinsynth_synthesis kinsynth_parse benchmark::benchmark)
target_compile_definitions(bench_synthesis PRIVATE
  KINSYNTH_PUMA560_MODEL="${PROJECT_SOURCE_DIR}/examples/robots/puma560.kin"
  KINSYNTH_ARM7_MODEL="${PROJECT_SOURCE_DIR}/examples/robots/arm7.kin")
kinsynth_warnings(bench_synthesis)
if(KINSYNTH_BUILD_TESTS)
  add_test(NAME bench_synthesis_smoke COMMAND bench_synthesis --benchmark_min_time=0.001)
endif()

# bench_runtime: runtime/ identification on generated code against the
# generic identification on the Model and against Ceres (optional, like
# KDL): the PUMA-560's reduced position model, and a UR5 measured by a
# tracker at an unknown place, whose code carries the placement too.
set(bench_ur5_model_file "${PROJECT_SOURCE_DIR}/examples/robots/ur5.kin")
set(ur5_reduced_model "${CMAKE_CURRENT_BINARY_DIR}/ur5_reduced_relative_position.kin")
add_custom_command(
  OUTPUT "${ur5_reduced_model}"
  COMMAND kinsynth::kinsynth synthesize "${bench_ur5_model_file}" --measure relative-position > "${ur5_reduced_model}.tmp"
  COMMAND "${CMAKE_COMMAND}" -E rename "${ur5_reduced_model}.tmp" "${ur5_reduced_model}"
  DEPENDS "${bench_ur5_model_file}" kinsynth::kinsynth
  COMMENT "kinsynth: synthesizing the UR5's reduced relative-position model"
  VERBATIM)
kinsynth_add_model(bench_ur5_relative_model
  MODEL "${ur5_reduced_model}" MEASURE relative-position AS_WRITTEN NAME ur5_relative_position)

find_package(Ceres QUIET)
set(bench_runtime_sources runtime_bench.cpp ratio_reporter.cpp identification_experiments.cpp)
if(Ceres_FOUND)
  list(APPEND bench_runtime_sources ceres_identification.cpp)
else()
  message(STATUS "Ceres not found: bench_runtime runs without the Ceres baselines")
  list(APPEND bench_runtime_sources ceres_unavailable.cpp)
endif()
add_executable(bench_runtime ${bench_runtime_sources})
target_link_libraries(bench_runtime PRIVATE
  bench_puma560_reduced_model bench_ur5_relative_model kinsynth::runtime kinsynth_estimation kinsynth_parse
  benchmark::benchmark)
if(Ceres_FOUND)
  target_link_libraries(bench_runtime PRIVATE Ceres::ceres)
endif()
target_compile_definitions(bench_runtime PRIVATE
  KINSYNTH_PUMA560_REDUCED_MODEL="${puma560_reduced_model}")
kinsynth_warnings(bench_runtime)
if(KINSYNTH_BUILD_TESTS)
  add_test(NAME bench_runtime_smoke COMMAND bench_runtime --benchmark_min_time=0.001)
endif()
