# The support header of generated code (standard library only, no Eigen):
# every header `kinsynth generate` writes includes it.
add_library(kinsynth_generated_support INTERFACE)
add_library(kinsynth::generated_support ALIAS kinsynth_generated_support)
set_target_properties(kinsynth_generated_support PROPERTIES EXPORT_NAME generated_support)
target_include_directories(kinsynth_generated_support INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(kinsynth_generated_support INTERFACE cxx_std_17)

# Header-only identification on top of generated models; needs Eigen only
# (never GiNaC or the generator's libraries).
add_library(kinsynth_runtime INTERFACE)
add_library(kinsynth::runtime ALIAS kinsynth_runtime)
set_target_properties(kinsynth_runtime PROPERTIES EXPORT_NAME runtime)
target_include_directories(kinsynth_runtime INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(kinsynth_runtime INTERFACE Eigen3::Eigen kinsynth::generated_support)
target_compile_features(kinsynth_runtime INTERFACE cxx_std_20)

# Both are exported (kinsynth::runtime, kinsynth::generated_support) by the
# install rules of cmake/KinsynthPackage.cmake; the headers keep their
# "kinsynth/..." include path.
install(TARGETS kinsynth_generated_support kinsynth_runtime EXPORT kinsynthTargets)
install(DIRECTORY include/ DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
