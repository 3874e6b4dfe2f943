add_library(kinsynth_synthesis STATIC
  column_strategy.cpp
  column_selection.cpp
  chain_geometry.cpp
  synthesis_rules.cpp
  reduced_model.cpp
  rank_proof.cpp
  synthesize.cpp)
target_link_libraries(kinsynth_synthesis PUBLIC kinsynth_analysis PRIVATE fmt::fmt)
kinsynth_warnings(kinsynth_synthesis)
