<?xml version="1.0"?>
<!-- The reference robot of examples/robots/scara.kin written as URDF from its table; the end frame is link "flange". -->
<robot name="scara">
  <link name="base_link"/>
  <link name="link1"/>
  <joint name="q1" type="revolute">
    <parent link="base_link"/>
    <child link="link1"/>
    <origin xyz="0.0 0.0 0.4" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6179938779914944" upper="2.6179938779914944" effort="100" velocity="1"/>
  </joint>
  <link name="link2"/>
  <joint name="q2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.25 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.530727415391778" upper="2.530727415391778" effort="100" velocity="1"/>
  </joint>
  <link name="link3"/>
  <joint name="q3" type="prismatic">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0.16 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.2" upper="0.0" effort="100" velocity="1"/>
  </joint>
  <link name="link4"/>
  <joint name="q4" type="revolute">
    <parent link="link3"/>
    <child link="link4"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="100" velocity="1"/>
  </joint>
  <link name="flange"/>
  <joint name="flange_joint" type="fixed">
    <parent link="link4"/>
    <child link="flange"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
  </joint>
</robot>
