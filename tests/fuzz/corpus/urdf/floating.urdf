<?xml version="1.0"?>
<!-- a floating base: six motions in one joint -->
<robot name="floating">
  <link name="world"/>
  <link name="body"/>
  <joint name="free_base" type="floating">
    <parent link="world"/><child link="body"/>
  </joint>
</robot>
