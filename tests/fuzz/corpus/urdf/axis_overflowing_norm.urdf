<?xml version="1.0"?>
<!-- finger_joint mimics j1 and lies on the chain base_link -> finger -->
<robot name="mimic">
  <link name="base_link"/>
  <link name="link1"/>
  <link name="finger"/>
  <joint name="j1" type="revolute">
    <parent link="base_link"/><child link="link1"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <joint name="finger_joint" type="revolute">
    <parent link="link1"/><child link="finger"/>
    <origin xyz="0.3 0 0"/>
    <axis xyz="01e308 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/>
    2mimic joint="j1" multiplier="-1" offset="0"/>
  </joint>
</robot>
