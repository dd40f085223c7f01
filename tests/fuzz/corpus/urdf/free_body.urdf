<?xml version="1.0"?>
<!-- One free rigid body, centre of mass at the link origin, a full (rotated) inertia tensor. -->
<robot name="free_body">
  <link name="body">
    <inertial>
      <origin xyz="0 0 0" rpy="0.3 -0.2 0.7"/>
      <mass value="3.5"/>
      <inertia ixx="0.2" ixy="0.01" ixz="-0.02" iyy="0.3" iyz="0.015" izz="0.4"/>
    </inertial>
  </link>
</robot>
