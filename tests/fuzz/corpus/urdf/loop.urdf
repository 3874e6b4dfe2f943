<?xml version="1.0"?>
<!-- link_a -> link_b -> link_a: a closed loop, not a tree -->
<robot name="loop">
  <link name="link_a"/>
  <link name="link_b"/>
  <joint name="a_to_b" type="revolute">
    <parent link="link_a"/><child link="link_b"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <joint name="b_to_a" type="revolute">
    <parent link="link_b"/><child link="link_a"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>
