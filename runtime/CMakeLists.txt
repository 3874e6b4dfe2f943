# kinsynth_header_library(<name>): the INTERFACE target kinsynth_<name> of the
# headers under include/, with its alias kinsynth::<name> and that name when
# exported.
function(kinsynth_header_library name)
  add_library(kinsynth_${name} INTERFACE)
  add_library(kinsynth::${name} ALIAS kinsynth_${name})
  set_target_properties(kinsynth_${name} PROPERTIES EXPORT_NAME ${name})
  target_include_directories(kinsynth_${name} INTERFACE
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
endfunction()

# The support header of generated code (standard library only, no Eigen):
# every header `kinsynth generate` writes includes it.
kinsynth_header_library(generated_support)
target_compile_features(kinsynth_generated_support INTERFACE cxx_std_17)

# Header-only identification on top of generated models; needs Eigen only
# (never GiNaC or the generator's libraries).
kinsynth_header_library(runtime)
target_link_libraries(kinsynth_runtime INTERFACE Eigen3::Eigen kinsynth::generated_support)
target_compile_features(kinsynth_runtime INTERFACE cxx_std_20)

# Both are exported (kinsynth::runtime, kinsynth::generated_support) by the
# install rules of cmake/KinsynthPackage.cmake; the headers keep their
# "kinsynth/..." include path.
install(TARGETS kinsynth_generated_support kinsynth_runtime EXPORT kinsynthTargets)
install(DIRECTORY include/ DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
