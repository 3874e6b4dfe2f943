# Robot descriptions in and out: URDF read with Debian's urdfdom (calibrated
# copies written with TinyXML, which urdfdom itself uses), YAML joint tables
# with yaml-cpp.
find_package(urdfdom REQUIRED)
find_package(yaml-cpp REQUIRED)
add_library(kinsynth_urdf STATIC urdf_chain.cpp urdf_export.cpp joint_table.cpp joint_table_yaml.cpp dh_export.cpp)
target_link_libraries(kinsynth_urdf PUBLIC kinsynth_model
                      PRIVATE kinsynth_kinematics kinsynth_parse urdfdom::urdfdom_model yaml-cpp fmt::fmt)
kinsynth_warnings(kinsynth_urdf)
