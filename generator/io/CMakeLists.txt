# kinsynth_io: the file formats at the edges of the tool: the model
# language's printer, the measurement files, and robot descriptions in and
# out (URDF read with Debian's urdfdom, calibrated copies written with
# TinyXML, which urdfdom itself uses; YAML joint tables with yaml-cpp; DH
# tables). The algorithm stages never include it; the command-line front
# end wires them to it.
find_package(urdfdom REQUIRED)
find_package(yaml-cpp REQUIRED)
add_library(kinsynth_io STATIC printer.cpp measurement_file.cpp residuals_csv.cpp
  urdf_chain.cpp urdf_export.cpp joint_table.cpp joint_table_yaml.cpp dh_export.cpp)
target_link_libraries(kinsynth_io PUBLIC kinsynth_model kinsynth_estimation
                      PRIVATE kinsynth_parse kinsynth_kinematics urdfdom::urdfdom_model yaml-cpp fmt::fmt)
kinsynth_warnings(kinsynth_io)
