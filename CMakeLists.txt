cmake_minimum_required(VERSION 3.22)
project(kinsynth VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(KINSYNTH_BUILD_TESTS "Build the doctest suites" ON)
option(KINSYNTH_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(KINSYNTH_WERROR "Treat warnings in kinsynth's own code as errors" OFF)
option(KINSYNTH_BUILD_FUZZERS "Build the libFuzzer targets of tests/fuzz (clang; see .ci/fuzz)" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(KinsynthWarnings)
include(KinsynthTextEntries)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(GINAC REQUIRED IMPORTED_TARGET ginac cln)

add_subdirectory(generator)
# The runtime and the support header of generated code (header-only targets).
include(${PROJECT_SOURCE_DIR}/runtime/CMakeLists.txt)
# Install rules, find_package(kinsynth) support and kinsynth_add_model().
include(KinsynthPackage)
# The checked-in generated/ code and its update-generated target.
include(KinsynthGenerated)

if(KINSYNTH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(KINSYNTH_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "KINSYNTH_BUILD_FUZZERS needs clang's libFuzzer; configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_subdirectory(tests/fuzz)
endif()

if(KINSYNTH_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  else()
    message(STATUS "Google Benchmark not found: benchmarks are not built")
  endif()
endif()
