<?xml version="1.0"?>
<!-- The reference robot of examples/robots/arm7.kin written as URDF from its table; the end frame is link "flange". -->
<robot name="arm7">
  <link name="base_link"/>
  <link name="link1"/>
  <joint name="q1" type="revolute">
    <parent link="base_link"/>
    <child link="link1"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.4 0.0 0.0"/>
    <axis xyz="4 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" effort="100" velocity="1"/>
  </joint>
  <link name="link2"/>
  <joint name="q2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.0 0.0 0.34" rpy="-1.5707963267948966 0.0 4.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.09443951023931953" effort="100" velocity="1"/>
  </joint>
  <link name="link3"/>
  <joint name="q3" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0.0 0.0 0.0" rpy="1.5707963267948966 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" effort="100" velocity="1"/>
  </joint>
  <link name="link4"/>
  <joint name="q4" type="revolute">
    <parent link="link3"/>
    <child link="link4"/>
    <origin xyz="0.0 0.0 0.4" rpy="1.5707963267948966 0.0 0.0"/>
    <axis xyz="1 0 1"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="100" velocity="1"/>
  </joint>
  <link name="link5"/>
  <joint name="q5" type="revolute">
    <parent link="link4"/>
    <child link="link5"/>
    <origin xyz="1.0 0.0 0.0" rpy="-1.5707963267948966 0.0 0.0"/>
    <axis xyz="1 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" effort="100" velocity="1"/>
  </joint>
  <link name="link6"/>
  <joint name="q6" type="revolute">
    <parent link="link5"/>
    <child link="link6"/>
    <origin xyz="0.0 0.0 0.4" rpy="-1.5707963535897932 0.0 0.0"/>
    <axis xyz="1 1 0"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="100" velocity="1"/>
  </joint>
  <link name="link7"/>
  <joint name="q7" type="revolute">
    <parent link="link6"/>
    <child link="link7"/>
    <origin xyz="1.0 0.0 0.0" rpy="1.5707963267948966 0.0 0.0"/>
    <axis xyz="5 0 1"/>
    <limit lower="-3.0543261909900767" upper="3.0543261909900767" effort="100" velocity="1"/>
  </joint>
  <link name="flange"/>
  <joint name="flange_joint" type="fixed">
    <parent link="link7"/>
    <child link="flange"/>
    <origin xyz="0.0 0.0 0.126" rpy="0.0 0.0 0.0"/>
  </joint>
</robot>
