# A consumer of the installed package's header-only runtime:
# find_package(kinsynth) and a target linking kinsynth::runtime, which must
# bring Eigen and the runtime headers with it.
cmake_minimum_required(VERSION 3.22)
project(kinsynth_runtime_consumer LANGUAGES CXX)

find_package(kinsynth REQUIRED)

get_target_property(runtime_links kinsynth::runtime INTERFACE_LINK_LIBRARIES)
if(NOT "Eigen3::Eigen" IN_LIST runtime_links)
  message(FATAL_ERROR "kinsynth::runtime does not link Eigen3::Eigen (links: ${runtime_links})")
endif()

add_executable(rank_of_dependent_columns main.cpp)
target_link_libraries(rank_of_dependent_columns PRIVATE kinsynth::runtime)
