# kinsynth_symbolic: the kinematics as GiNaC expressions (symbolic frames,
# derivatives, numeric evaluation of the symbolic form).
add_library(kinsynth_symbolic STATIC
  number.cpp
  definition_list.cpp
  elementary_matrix.cpp
  symbolic_chain.cpp
  numeric_evaluation.cpp
  chain_derivative.cpp
  information_matrix.cpp)
target_link_libraries(kinsynth_symbolic PUBLIC kinsynth_model PkgConfig::GINAC)
kinsynth_warnings(kinsynth_symbolic)
