<?xml version="1.0"?>
<!-- A 100 kg free plate standing on four r = 5 mm sole-corner spheres at the corners of HRP-2's right sole
     rectangle (x in [-0.100, 0.130], y in [-0.075, 0.056]; sphere bottoms on the link's z = 0). Its centre of
     mass is off the rectangle's centre by half the half-length in x and 0.3 of the half-width in y, so the
     static corner loads are 981/4 x (1.8, 1.2, 0.8, 0.2) N: one corner carries 441 N. -->
<robot name="plate">
  <link name="plate">
    <inertial>
      <origin xyz="0.0725 0.01015 0.02" rpy="0 0 0"/>
      <mass value="100.0"/>
      <inertia ixx="0.164" iyy="0.46" izz="0.584" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <collision name="plate_sole_corner_fl">
      <origin xyz="0.13 0.056 0.005" rpy="0 0 0"/>
      <geometry><sphere radius="0.005"/></geometry>
    </collision>
    <collision name="plate_sole_corner_fr">
      <origin xyz="0.13 -0.075 0.005" rpy="0 0 0"/>
      <geometry><sphere radius="0.005"/></geometry>
    </collision>
    <collision name="plate_sole_corner_bl">
      <origin xyz="-0.1 0.056 0.005" rpy="0 0 0"/>
      <geometry><sphere radius="0.005"/></geometry>
    </collision>
    <collision name="plate_sole_corner_br">
      <origin xyz="-0.1 -0.075 0.005" rpy="0 0 0"/>
      <geometry><sphere radius="0.005"/></geometry>
    </collision>
  </link>
</robot>
