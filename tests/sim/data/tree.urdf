<?xml version="1.0"?>
<!-- A small floating tree for the engine tests: two branches from the root, tilted joint frames, a
     non-principal axis, a prismatic and a continuous joint, and links welded by fixed joints (one carries
     mass, one carries only a contact sphere). Depth-first joint order (urdfdom orders children by joint
     name): a1, a2, b1, b2. -->
<robot name="tree">
  <link name="base">
    <inertial>
      <origin xyz="0.02 0 0.05" rpy="0 0 0"/>
      <mass value="5.0"/>
      <inertia ixx="0.06" iyy="0.05" izz="0.04" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <collision name="base_box"><geometry><box size="0.3 0.2 0.2"/></geometry></collision>
  </link>

  <joint name="a1" type="revolute">
    <parent link="base"/><child link="arm_a1"/>
    <origin xyz="0.1 0.15 0.0" rpy="0.1 0 0.2"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="50" velocity="5"/>
  </joint>
  <link name="arm_a1">
    <inertial>
      <origin xyz="0 0.02 -0.15" rpy="0.2 0.1 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.012" iyy="0.011" izz="0.003" ixy="0.0005" ixz="0" iyz="0.0002"/>
    </inertial>
  </link>
  <joint name="a2" type="revolute">
    <parent link="arm_a1"/><child link="arm_a2"/>
    <origin xyz="0 0 -0.3" rpy="0 0.3 0"/>
    <axis xyz="0.6 0.8 0"/>
    <limit lower="-2" upper="2" effort="50" velocity="5"/>
  </joint>
  <link name="arm_a2">
    <inertial>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.006" iyy="0.006" izz="0.001" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="a2_tip_fixed" type="fixed">
    <parent link="arm_a2"/><child link="arm_a2_tip"/>
    <origin xyz="0.05 0 -0.2" rpy="0.4 0 -0.3"/>
  </joint>
  <link name="arm_a2_tip">
    <inertial>
      <origin xyz="0.01 0.02 -0.03" rpy="0 0.5 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.0009" iyy="0.0007" izz="0.0005" ixy="0" ixz="0.0001" iyz="0"/>
    </inertial>
  </link>
  <joint name="a2_tip_corner_fixed" type="fixed">
    <parent link="arm_a2_tip"/><child link="a_sole_corner"/>
    <origin xyz="0 0 -0.05" rpy="0 0 0"/>
  </joint>
  <link name="a_sole_corner">
    <collision name="a_sole_corner_sphere"><geometry><sphere radius="0.005"/></geometry></collision>
  </link>

  <joint name="b1" type="prismatic">
    <parent link="base"/><child link="slider_b1"/>
    <origin xyz="-0.1 -0.15 0.0" rpy="0 0 -0.4"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.2" upper="0.2" effort="100" velocity="1"/>
  </joint>
  <link name="slider_b1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.9"/>
      <inertia ixx="0.002" iyy="0.002" izz="0.002" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="b2" type="continuous">
    <parent link="slider_b1"/><child link="wheel_b2"/>
    <origin xyz="0 -0.05 -0.1" rpy="0.5 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="wheel_b2">
    <inertial>
      <origin xyz="0.03 0 -0.02" rpy="0 0 0"/>
      <mass value="0.7"/>
      <inertia ixx="0.003" iyy="0.002" izz="0.004" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <collision name="wheel"><geometry><cylinder radius="0.05" length="0.03"/></geometry></collision>
  </link>
</robot>
