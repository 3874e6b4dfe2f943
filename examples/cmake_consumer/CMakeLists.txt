# A project that uses an installed kinsynth: the specialised code of the
# PUMA-560's calibration model for position measurements (synthesised by
# `kinsynth generate`, 25 parameters) is generated at build time and linked
# as an ordinary library.
#
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<kinsynth install prefix>
#   cmake --build build && build/print_pose 0 -0.5 1 0 0.3 0
cmake_minimum_required(VERSION 3.22)
project(kinsynth_cmake_consumer LANGUAGES CXX)

find_package(kinsynth 0.1 REQUIRED)

set(PUMA560_MODEL "${CMAKE_CURRENT_SOURCE_DIR}/../robots/puma560.kin"
    CACHE FILEPATH "the PUMA-560 model file")
kinsynth_add_model(puma560_model MODEL "${PUMA560_MODEL}" MEASURE position NAME puma560)

add_executable(print_pose main.cpp)
target_link_libraries(print_pose PRIVATE puma560_model)
target_compile_features(print_pose PRIVATE cxx_std_20)
# The generated code promises to compile cleanly under strict warnings.
target_compile_options(print_pose PRIVATE -Wall -Wextra -Wpedantic -Werror)
