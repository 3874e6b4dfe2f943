<?xml version="1.0"?>
<!-- The reference robot of examples/robots/planar2r.kin written as URDF from its table; the end frame is link "flange". -->
<robot name="planar2r">
  <link name="base_link"/>
  <link name="link1"/>
  <joint name="q1" type="revolute">
    <parent link="base_link"/>
    <child link="link1"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="100" velocity="1"/>
  </joint>
  <link name="link2"/>
  <joint name="q2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.25 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="100" velocity="1"/>
  </joint>
  <link name="flange"/>
  <joint name="flange_joint" type="fixed">
    <parent link="link2"/>
    <child link="flange"/>
    <origin xyz="0.16 0.0 0.0" rpy="0.0 0.0 0.0"/>
  </joint>
</robot>
