<?xml version="1.0" ?>
<robot name="panda_mdh">
  <!-- A 7-joint arm whose joint frames are the modified DH frames of its
       manufacturer's table (Franka Emika Panda), for the DH export tests. -->
  <link name="link0"/>
  <link name="link1"/>
  <link name="link2"/>
  <link name="link3"/>
  <link name="link4"/>
  <link name="link5"/>
  <link name="link6"/>
  <link name="link7"/>
  <link name="link8"/>
  <link name="hand"/>
  <joint name="joint1" type="revolute">
    <origin rpy="0 0 0" xyz="0 0 0.333"/>
    <parent link="link0"/><child link="link1"/>
    <axis xyz="0 0 1"/>
    <limit effort="87" lower="-2.8973" upper="2.8973" velocity="2.175"/>
  </joint>
  <joint name="joint2" type="revolute">
    <origin rpy="-1.5707963267948966 0 0" xyz="0 0 0"/>
    <parent link="link1"/><child link="link2"/>
    <axis xyz="0 0 1"/>
    <limit effort="87" lower="-1.7628" upper="1.7628" velocity="2.175"/>
  </joint>
  <joint name="joint3" type="revolute">
    <origin rpy="1.5707963267948966 0 0" xyz="0 -0.316 0"/>
    <parent link="link2"/><child link="link3"/>
    <axis xyz="0 0 1"/>
    <limit effort="87" lower="-2.8973" upper="2.8973" velocity="2.175"/>
  </joint>
  <joint name="joint4" type="revolute">
    <origin rpy="1.5707963267948966 0 0" xyz="0.0825 0 0"/>
    <parent link="link3"/><child link="link4"/>
    <axis xyz="0 0 1"/>
    <limit effort="87" lower="-3.0718" upper="-0.0698" velocity="2.175"/>
  </joint>
  <joint name="joint5" type="revolute">
    <origin rpy="-1.5707963267948966 0 0" xyz="-0.0825 0.384 0"/>
    <parent link="link4"/><child link="link5"/>
    <axis xyz="0 0 1"/>
    <limit effort="12" lower="-2.8973" upper="2.8973" velocity="2.61"/>
  </joint>
  <joint name="joint6" type="revolute">
    <origin rpy="1.5707963267948966 0 0" xyz="0 0 0"/>
    <parent link="link5"/><child link="link6"/>
    <axis xyz="0 0 1"/>
    <limit effort="12" lower="-0.0175" upper="3.7525" velocity="2.61"/>
  </joint>
  <joint name="joint7" type="revolute">
    <origin rpy="1.5707963267948966 0 0" xyz="0.088 0 0"/>
    <parent link="link6"/><child link="link7"/>
    <axis xyz="0 0 1"/>
    <limit effort="12" lower="-2.8973" upper="2.8973" velocity="2.61"/>
  </joint>
  <joint name="joint8" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0.107"/>
    <parent link="link7"/><child link="link8"/>
  </joint>
  <joint name="hand_joint" type="fixed">
    <origin rpy="0 0 -0.7853981633974483" xyz="0 0 0"/>
    <parent link="link8"/><child link="hand"/>
  </joint>
</robot>
