<?xml version="1.0"?>
<!-- One free rigid body whose centre of mass is off the link origin and whose inertial frame is rotated,
     so that the CoM ↔ link-origin conversions and the inertia rotation are exercised. A box collides. -->
<robot name="free_body">
  <link name="body">
    <inertial>
      <origin xyz="0.1 -0.05 0.2" rpy="0.3 -0.2 0.5"/>
      <mass value="3.0"/>
      <inertia ixx="0.05" iyy="0.04" izz="0.03" ixy="0.002" ixz="-0.001" iyz="0.003"/>
    </inertial>
    <collision name="hull">
      <origin xyz="0.1 -0.05 0.2" rpy="0 0 0"/>
      <geometry><box size="0.3 0.2 0.1"/></geometry>
    </collision>
  </link>
</robot>
