# Header-only identification on top of generated models; needs Eigen only
# (never GiNaC or the generator's libraries).
if(NOT TARGET kinsynth_runtime)
  add_library(kinsynth_runtime INTERFACE)
  target_include_directories(kinsynth_runtime INTERFACE
    $<BUILD_INTERFACE:${CMAKE_CURRENT_LIST_DIR}/include>
    $<INSTALL_INTERFACE:include>)
  target_link_libraries(kinsynth_runtime INTERFACE Eigen3::Eigen)
  target_compile_features(kinsynth_runtime INTERFACE cxx_std_20)
endif()
