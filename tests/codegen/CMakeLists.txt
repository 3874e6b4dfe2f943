# kinsynth_codegen: every reference robot, both measurement types, is
# generated at build time by the kinsynth binary into the build tree and
# compiled with -Werror; the generated functions must equal the numeric
# kinematics and central differences.
set(KINSYNTH_CODEGEN_ROBOTS planar2r scara puma560 stanford arm7)
set(generated_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(robots_dir ${PROJECT_SOURCE_DIR}/examples/robots)

# Writes ${generated_dir}/<name>.hpp for one model file and measurement.
function(kinsynth_test_header model_file measure name)
  add_custom_command(
    OUTPUT ${generated_dir}/${name}.hpp
    COMMAND kinsynth generate ${model_file} --measure ${measure} --as-written --name ${name} --out ${generated_dir} --force
    DEPENDS kinsynth ${model_file}
    COMMENT "Generating ${name}.hpp"
    VERBATIM)
endfunction()

# An executable checking one generated header against the numeric
# kinematics, compiled with -Werror.
# The numeric kinematics come from `reference` (the kinsynth libraries by
# default).
function(kinsynth_codegen_accuracy_target target model_file measure name reference)
  if(measure STREQUAL "pose")
    set(is_pose 1)
  else()
    set(is_pose 0)
  endif()
  kinsynth_test(${target} main.cpp generated_matches_kinematics_test.cpp ${generated_dir}/${name}.hpp)
  target_include_directories(${target} PRIVATE ${generated_dir})
  target_compile_definitions(${target} PRIVATE
    KINSYNTH_GENERATED_HEADER="${name}.hpp"
    KINSYNTH_GENERATED_NAMESPACE=${name}
    KINSYNTH_MODEL_PATH="${model_file}"
    KINSYNTH_MEASURE_POSE=${is_pose})
  target_compile_options(${target} PRIVATE -Werror)
  target_link_libraries(${target} PRIVATE ${reference} kinsynth::generated_support)
endfunction()

# test_codegen_<name>: the generated header for one model and measurement
# against the numeric kinematics.
function(kinsynth_codegen_accuracy_test model_file measure name)
  kinsynth_test_header(${model_file} ${measure} ${name})
  kinsynth_codegen_accuracy_target(test_codegen_${name} ${model_file} ${measure} ${name} "kinsynth_kinematics;kinsynth_parse")
endfunction()

set(codegen_test_targets test_codegen_properties test_codegen_generator)
foreach(robot IN LISTS KINSYNTH_CODEGEN_ROBOTS)
  foreach(measure position pose)
    kinsynth_codegen_accuracy_test(${robots_dir}/${robot}.kin ${measure} ${robot}_${measure})
    list(APPEND codegen_test_targets test_codegen_${robot}_${measure})
  endforeach()
endforeach()
# Models of tests/codegen/models: fixed parameters, a fixed joint offset and
# constants (folded into numbers), no free parameter at all, a single
# prismatic joint.
foreach(model puma560_reduced mixed_chain all_fixed single_slide)
  foreach(measure position pose)
    kinsynth_codegen_accuracy_test(${CMAKE_CURRENT_SOURCE_DIR}/models/${model}.kin ${measure} ${model}_${measure})
    list(APPEND codegen_test_targets test_codegen_${model}_${measure})
  endforeach()
endforeach()

# Where the compiler has no vector extensions, the batch functions go one
# pose at a time (support::Lanes<T> of one pose). KINSYNTH_SUPPORT_NO_VECTORS
# takes that path with GCC too: the PUMA-560's pose header and the Stanford
# arm's prismatic joint, built a second time so.
foreach(name puma560_pose stanford_position)
  string(REGEX REPLACE "_(position|pose)$" "" robot ${name})
  string(REGEX MATCH "(position|pose)$" measure ${name})
  set(target test_codegen_${name}_no_vectors)
  kinsynth_codegen_accuracy_target(${target} ${robots_dir}/${robot}.kin ${measure} ${name}
    "kinsynth_kinematics;kinsynth_parse")
  target_compile_definitions(${target} PRIVATE KINSYNTH_SUPPORT_NO_VECTORS)
  # The header is written by the default test's command.
  add_dependencies(${target} test_codegen_${name})
  list(APPEND codegen_test_targets ${target})
endforeach()

# In a build for SSE2 on a processor with AVX2, the double batch functions
# take the four-lane path compiled for AVX2 (support::wide_lanes_available);
# KINSYNTH_SUPPORT_NO_DISPATCH keeps them on the two-lane code, which a
# processor without AVX2 runs: the PUMA-560's pose header built so too.
set(target test_codegen_puma560_pose_two_lanes)
kinsynth_codegen_accuracy_target(${target} ${robots_dir}/puma560.kin pose puma560_pose
  "kinsynth_kinematics;kinsynth_parse")
target_compile_definitions(${target} PRIVATE KINSYNTH_SUPPORT_NO_DISPATCH)
add_dependencies(${target} test_codegen_puma560_pose)
list(APPEND codegen_test_targets ${target})

# With AVX the support header holds a frame's columns as four-double
# vectors and builds the joint Jacobian with one vector cross product per
# joint, where the default x86-64 target (SSE2) uses two lanes and a scalar.
# Unless the whole build already targets an -march, the accuracy tests of
# headers of both forms (frame by frame: PUMA-560, 7-joint arm, Stanford
# arm's prismatic joint, a lone slide; element by element: SCARA) are built
# a second time for x86-64-v3 (AVX2, FMA), where this machine runs it.
include(CheckCXXCompilerFlag)
include(CheckCXXSourceRuns)
check_cxx_compiler_flag(-march=x86-64-v3 KINSYNTH_COMPILER_TAKES_X86_64_V3)
if(NOT KINSYNTH_ARCH AND KINSYNTH_COMPILER_TAKES_X86_64_V3)
  check_cxx_source_runs(
    "int main() { return __builtin_cpu_supports(\"avx2\") && __builtin_cpu_supports(\"fma\") ? 0 : 1; }"
    KINSYNTH_HOST_RUNS_X86_64_V3)
endif()
if(NOT KINSYNTH_ARCH AND KINSYNTH_HOST_RUNS_X86_64_V3)
  # The numeric kinematics and the model reader they are checked against,
  # built for x86-64-v3 too: Eigen allocates with its own alignment where
  # AVX is on, so its objects must not cross between code built for the
  # two targets.
  set(reference_sources "")
  foreach(library kinsynth_error kinsynth_model kinsynth_parse kinsynth_kinematics)
    get_target_property(sources ${library} SOURCES)
    get_target_property(source_dir ${library} SOURCE_DIR)
    foreach(source IN LISTS sources)
      list(APPEND reference_sources ${source_dir}/${source})
    endforeach()
  endforeach()
  add_library(kinsynth_reference_x86_64_v3 STATIC ${reference_sources})
  target_include_directories(kinsynth_reference_x86_64_v3 PUBLIC ${PROJECT_SOURCE_DIR}/generator)
  target_link_libraries(kinsynth_reference_x86_64_v3 PUBLIC Eigen3::Eigen PRIVATE kinsynth::runtime fmt::fmt)
  target_compile_options(kinsynth_reference_x86_64_v3 PUBLIC -march=x86-64-v3)
  kinsynth_warnings(kinsynth_reference_x86_64_v3)
  foreach(name puma560_position puma560_pose arm7_pose stanford_position scara_pose single_slide_position)
    if(name MATCHES "_pose$")
      set(measure pose)
    else()
      set(measure position)
    endif()
    if(name MATCHES "^single_slide")
      set(model_file ${CMAKE_CURRENT_SOURCE_DIR}/models/single_slide.kin)
    else()
      string(REGEX REPLACE "_(position|pose)$" "" robot ${name})
      set(model_file ${robots_dir}/${robot}.kin)
    endif()
    set(target test_codegen_${name}_x86_64_v3)
    kinsynth_codegen_accuracy_target(${target} ${model_file} ${measure} ${name} kinsynth_reference_x86_64_v3)
    # With AVX, GCC 12 takes Eigen's packet loop over a 3-vector assigned to
    # a dynamic matrix for a read past it (the loop runs no packet there);
    # the generated code's own warnings are test_codegen_x86_64_v3_warnings'.
    target_compile_options(${target} PRIVATE -Wno-array-bounds)
    # The header is written by the default target's command.
    add_dependencies(${target} test_codegen_${name})
    list(APPEND codegen_test_targets ${target})
  endforeach()
else()
  message(STATUS "Generated code for x86-64-v3: accuracy not tested (built for -march=${KINSYNTH_ARCH}, "
                 "or compiler or machine without it)")
endif()

# No allocation, an automatic-differentiation scalar, the stated operation
# counts, and the polynomial
# sin/cos of the batch entry points, on generated headers.
kinsynth_test(test_codegen_properties main.cpp allocation_test.cpp automatic_differentiation_test.cpp
  polynomial_sincos_test.cpp operation_count_test.cpp ${PROJECT_SOURCE_DIR}/tests/support/malloc_counter.cpp
  ${generated_dir}/puma560_pose.hpp ${generated_dir}/arm7_position.hpp ${generated_dir}/scara_position.hpp)
target_include_directories(test_codegen_properties PRIVATE ${generated_dir} ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(test_codegen_properties PRIVATE kinsynth::generated_support)
target_compile_options(test_codegen_properties PRIVATE -Werror)
# Those headers are generated by the accuracy tests' targets; generating them
# there first keeps two targets from writing one file at the same time.
add_dependencies(test_codegen_properties test_codegen_puma560_pose test_codegen_arm7_position
  test_codegen_scara_position)

# The generator itself: templates, determinism across processes, the command.
kinsynth_test(test_codegen_generator main.cpp template_engine_test.cpp generate_command_test.cpp
  generated_strings_test.cpp
  ${PROJECT_SOURCE_DIR}/tests/support/shell_command.cpp)
target_include_directories(test_codegen_generator PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(test_codegen_generator PRIVATE kinsynth_codegen kinsynth_parse)
target_compile_definitions(test_codegen_generator PRIVATE
  KINSYNTH_EXECUTABLE="$<TARGET_FILE:kinsynth>"
  KINSYNTH_SCRATCH_DIR="${CMAKE_CURRENT_BINARY_DIR}/scratch")
add_dependencies(test_codegen_generator kinsynth)

# The generated code compiles warning-free with Clang as well, and, for
# x86-64-v3 (AVX2, FMA: columns of four doubles), with both compilers.
set(warning_flags -std=c++20 -Wall -Wextra -Wpedantic -Werror -I${generated_dir} -I${PROJECT_SOURCE_DIR}/runtime/include)
set(warning_source ${CMAKE_CURRENT_SOURCE_DIR}/warning_instantiation.cpp)
find_program(KINSYNTH_CLANGXX clang++)
if(KINSYNTH_CLANGXX)
  add_test(NAME test_codegen_clang_warnings COMMAND ${KINSYNTH_CLANGXX} ${warning_flags} -fsyntax-only -x c++ ${warning_source})
endif()
if(KINSYNTH_COMPILER_TAKES_X86_64_V3)
  # -O2 and code generation: GCC's array-bounds and uninitialised-value
  # checks run in the optimiser.
  add_test(NAME test_codegen_x86_64_v3_warnings
    COMMAND ${CMAKE_CXX_COMPILER} ${warning_flags} -O2 -march=x86-64-v3 -c ${warning_source} -o /dev/null)
  if(KINSYNTH_CLANGXX)
    add_test(NAME test_codegen_clang_x86_64_v3_warnings
      COMMAND ${KINSYNTH_CLANGXX} ${warning_flags} -march=x86-64-v3 -fsyntax-only -x c++ ${warning_source})
  endif()
endif()

# The generator lays its output out as clang-format does with
# templates/generated.clang-format, so the tool leaves every header unchanged
# (checked with the version Debian 12 ships; others may lay out differently).
find_program(KINSYNTH_CLANG_FORMAT clang-format-14)
if(KINSYNTH_CLANG_FORMAT)
  set(formatted_headers "")
  foreach(target IN LISTS codegen_test_targets)
    if(target MATCHES "^test_codegen_(.+_(position|pose))$")
      list(APPEND formatted_headers ${generated_dir}/${CMAKE_MATCH_1}.hpp)
    endif()
  endforeach()
  file(GLOB checked_in_headers ${PROJECT_SOURCE_DIR}/generated/*.hpp)
  add_test(NAME test_codegen_format
    COMMAND ${KINSYNTH_CLANG_FORMAT} --dry-run -Werror --style=file:${PROJECT_SOURCE_DIR}/templates/generated.clang-format
            ${formatted_headers} ${checked_in_headers} ${PROJECT_SOURCE_DIR}/runtime/include/kinsynth/generated_support.hpp
            ${PROJECT_SOURCE_DIR}/runtime/include/kinsynth/support_frame.hpp)
endif()

# Everything above in one target: make kinsynth_codegen_tests.
add_custom_target(kinsynth_codegen_tests DEPENDS ${codegen_test_targets})

# Generated headers in C++17 consumers (GCC, and Clang where there is one);
# the runtime's C++20 requirement stated.
add_test(NAME codegen_cxx17_consumer
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cxx17_consumer.sh ${CMAKE_CXX_COMPILER} ${PROJECT_SOURCE_DIR}/generated
                 ${PROJECT_SOURCE_DIR}/runtime/include "$<TARGET_PROPERTY:Eigen3::Eigen,INTERFACE_INCLUDE_DIRECTORIES>"
                 "${KINSYNTH_CLANGXX}")
