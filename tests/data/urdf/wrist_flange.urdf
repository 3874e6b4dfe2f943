<?xml version="1.0"?>
<!-- The wrist of an industrial arm: a joint about -x, then a flange with a
     pitch of 1.5708 rad, just beyond 90 deg. -->
<robot name="wrist">
  <link name="l5"/><link name="l6"/><link name="tool0"/>
  <joint name="a6" type="revolute"><parent link="l5"/><child link="l6"/>
    <origin xyz="0.215 0 0" rpy="0 0 0"/><axis xyz="-1 0 0"/>
    <limit lower="-6" upper="6" effort="1" velocity="1"/></joint>
  <joint name="flange" type="fixed"><parent link="l6"/><child link="tool0"/>
    <origin xyz="0.12 0.03 0.05" rpy="0 1.5708 0"/></joint>
</robot>
