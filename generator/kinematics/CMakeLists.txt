add_library(kinsynth_kinematics STATIC forward.cpp jacobian.cpp block_decomposition.cpp resolution.cpp)
target_link_libraries(kinsynth_kinematics PUBLIC kinsynth_model PRIVATE kinsynth::runtime fmt::fmt)
kinsynth_warnings(kinsynth_kinematics)
