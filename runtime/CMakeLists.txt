# The support header of generated code (standard library only, no Eigen):
# every header `kinsynth generate` writes includes it.
if(NOT TARGET kinsynth_generated_support)
  add_library(kinsynth_generated_support INTERFACE)
  add_library(kinsynth::generated_support ALIAS kinsynth_generated_support)
  target_include_directories(kinsynth_generated_support INTERFACE
    $<BUILD_INTERFACE:${CMAKE_CURRENT_LIST_DIR}/include>
    $<INSTALL_INTERFACE:include>)
  target_compile_features(kinsynth_generated_support INTERFACE cxx_std_17)
endif()

# Header-only identification on top of generated models; needs Eigen only
# (never GiNaC or the generator's libraries).
if(NOT TARGET kinsynth_runtime)
  add_library(kinsynth_runtime INTERFACE)
  target_include_directories(kinsynth_runtime INTERFACE
    $<BUILD_INTERFACE:${CMAKE_CURRENT_LIST_DIR}/include>
    $<INSTALL_INTERFACE:include>)
  target_link_libraries(kinsynth_runtime INTERFACE Eigen3::Eigen kinsynth_generated_support)
  target_compile_features(kinsynth_runtime INTERFACE cxx_std_20)
endif()
