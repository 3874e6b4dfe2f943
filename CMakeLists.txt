cmake_minimum_required(VERSION 3.22)
project(kinsynth VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Tests and benchmarks are kinsynth's own business: on by default only when
# kinsynth is the project being built, not when a parent project adds it.
option(KINSYNTH_BUILD_TESTS "Build the doctest suites" ${PROJECT_IS_TOP_LEVEL})
option(KINSYNTH_BUILD_BENCH "Build the Google Benchmark programs" ${PROJECT_IS_TOP_LEVEL})
option(KINSYNTH_WERROR "Treat warnings in kinsynth's own code as errors" OFF)
option(KINSYNTH_BUILD_FUZZERS "Build the libFuzzer targets of tests/fuzz (clang; see .ci/fuzz)" OFF)

# The instruction set to compile for, as a controller build chooses it
# (x86-64-v3, native, ...); empty: the compiler's default target. Debian's
# KDL and Ceres, which the benchmarks link and which take Eigen objects in
# their interfaces, are built for the default target with Eigen's 16-byte
# alignment; this build keeps that alignment so that the objects pass
# between them unchanged (with AVX's default of 32 bytes, bench_puma560
# crashed).
set(KINSYNTH_ARCH "" CACHE STRING "-march to compile for (e.g. x86-64-v3 or native; empty: the compiler's default)")
if(KINSYNTH_ARCH)
  add_compile_options("-march=${KINSYNTH_ARCH}")
  add_compile_definitions(EIGEN_MAX_ALIGN_BYTES=16)
endif()

# ccache when it is installed, unless switched off or the user chose a
# compiler launcher of their own (CMAKE_CXX_COMPILER_LAUNCHER, as a variable
# or in the environment), which is always respected.
find_program(KINSYNTH_CCACHE_PROGRAM ccache DOC "ccache, the compiler launcher used by KINSYNTH_USE_CCACHE")
if(KINSYNTH_CCACHE_PROGRAM)
  set(kinsynth_ccache_default ON)
else()
  set(kinsynth_ccache_default OFF)
endif()
option(KINSYNTH_USE_CCACHE "Compile through ccache (default: on when ccache is found)" ${kinsynth_ccache_default})
if(KINSYNTH_USE_CCACHE AND NOT DEFINED CMAKE_CXX_COMPILER_LAUNCHER AND NOT DEFINED ENV{CMAKE_CXX_COMPILER_LAUNCHER})
  if(KINSYNTH_CCACHE_PROGRAM)
    set(CMAKE_CXX_COMPILER_LAUNCHER "${KINSYNTH_CCACHE_PROGRAM}")
  else()
    message(WARNING "KINSYNTH_USE_CCACHE is ON but no ccache was found: compiling without it")
  endif()
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)
include(KinsynthWarnings)
include(KinsynthEmbedTextFiles)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(GINAC REQUIRED IMPORTED_TARGET ginac cln)

# The runtime and the support header of generated code (header-only targets
# kinsynth::runtime and kinsynth::generated_support), which the generator
# uses too.
add_subdirectory(runtime)
add_subdirectory(generator)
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
