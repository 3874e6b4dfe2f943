<?xml version="1.0"?>
<!-- joint j1 has type "helical", which URDF does not define -->
<robot name="unknown_type">
  <link name="base_link"/>
  <link name="link1"/>
  <joint name="j1" type="helical">
    <parent link="base_link"/><child link="link1"/>
    <axis xyz="0 0 1"/>
  </joint>
</robot>
