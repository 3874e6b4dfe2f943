# kinsynth_symbolic: the kinematics as GiNaC expressions (symbolic frames
# with their bound temporaries, the information matrix).
add_library(kinsynth_symbolic STATIC
  number.cpp
  definition_list.cpp
  elementary_matrix.cpp
  symbolic_chain.cpp
  information_matrix.cpp)
target_link_libraries(kinsynth_symbolic PUBLIC kinsynth_model PkgConfig::GINAC)
kinsynth_warnings(kinsynth_symbolic)
