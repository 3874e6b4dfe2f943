# The identifiability analysis of section 3 of the paper: complete model,
# aggregated Jacobian, rank decision, classification, relations, closed forms
# (their reports are in generator/report).
add_library(kinsynth_analysis STATIC
  measurement.cpp
  complete_model.cpp
  seeded_random.cpp
  joint_sampling.cpp
  aggregated_jacobian.cpp
  rank.cpp
  relations.cpp
  classification.cpp
  closed_form.cpp
  measuring_frame.cpp
  identifiability.cpp)
target_link_libraries(kinsynth_analysis PUBLIC kinsynth_kinematics kinsynth::runtime PRIVATE fmt::fmt)
kinsynth_warnings(kinsynth_analysis)
