<?xml version="1.0"?>
<!-- A small floating tree exercising every supported feature: off-axis joint origins (rpy), a general joint axis,
     negative axis, continuous, prismatic (general axis), and fixed joints (a massive sensor merged into its parent,
     a chain of two fixed links, a massless tool frame). Inertia tensors are diagonal in rotated inertial frames:
     MuJoCo diagonalizes full tensors iteratively (to about 1e-10), which would blur the 1e-9 comparison. -->
<robot name="floating_tree">
  <link name="torso">
    <inertial><origin xyz="0.02 -0.01 0.05" rpy="0.1 0.2 0.3"/><mass value="6"/>
      <inertia ixx="0.12" ixy="0" ixz="0" iyy="0.09" iyz="0" izz="0.07"/></inertial>
  </link>
  <joint name="imu_mount" type="fixed">
    <parent link="torso"/><child link="imu"/><origin xyz="-0.1 0.02 0.2" rpy="0 0.3 0"/>
  </joint>
  <link name="imu">
    <inertial><origin xyz="0.01 0 0"/><mass value="0.4"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.0015"/></inertial>
  </link>
  <joint name="left_hip" type="revolute">
    <parent link="torso"/><child link="left_thigh"/><origin xyz="0 0.1 -0.05" rpy="0.2 0 -0.1"/><axis xyz="1 0 0"/>
    <limit lower="-1.0" upper="1.2" effort="50" velocity="4"/>
  </joint>
  <link name="left_thigh">
    <inertial><origin xyz="0 0 -0.15"/><mass value="2"/><inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.003"/></inertial>
  </link>
  <joint name="left_knee" type="revolute">
    <parent link="left_thigh"/><child link="left_shank"/><origin xyz="0 0 -0.3"/><axis xyz="0 -1 0"/>
    <limit lower="-0.1" upper="2.4" effort="60" velocity="5"/>
  </joint>
  <link name="left_shank">
    <inertial><origin xyz="0.01 0 -0.14" rpy="0 0 0.4"/><mass value="1.5"/><inertia ixx="0.015" ixy="0" ixz="0" iyy="0.014" iyz="0" izz="0.004"/></inertial>
  </link>
  <joint name="left_ankle_fixed" type="fixed">
    <parent link="left_shank"/><child link="left_ankle"/><origin xyz="0 0 -0.3" rpy="0 0 0.5"/>
  </joint>
  <link name="left_ankle">
    <inertial><origin xyz="0.03 0 -0.02"/><mass value="0.7"/><inertia ixx="0.002" ixy="0" ixz="0" iyy="0.004" iyz="0" izz="0.004"/></inertial>
  </link>
  <joint name="left_sole_fixed" type="fixed">
    <parent link="left_ankle"/><child link="left_sole"/><origin xyz="0 0 -0.08"/>
  </joint>
  <link name="left_sole"/>
  <joint name="right_hip" type="continuous">
    <parent link="torso"/><child link="right_thigh"/><origin xyz="0 -0.1 -0.05"/><axis xyz="0.3 0.4 0.866025403784"/>
  </joint>
  <link name="right_thigh">
    <inertial><origin xyz="0 0 -0.15"/><mass value="2"/><inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.003"/></inertial>
  </link>
  <joint name="right_slider" type="prismatic">
    <parent link="right_thigh"/><child link="right_shank"/><origin xyz="0 0 -0.3" rpy="0.1 0 0"/><axis xyz="0 0.6 -0.8"/>
    <limit lower="-0.1" upper="0.1" effort="100" velocity="1"/>
  </joint>
  <link name="right_shank">
    <inertial><origin xyz="0 0.02 -0.1" rpy="0.2 0.1 0"/><mass value="1.2"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.011" iyz="0" izz="0.002"/></inertial>
  </link>
  <joint name="right_tool_fixed" type="fixed">
    <parent link="right_shank"/><child link="right_tool"/><origin xyz="0.05 0 -0.2" rpy="0.3 0.2 0.1"/>
  </joint>
  <link name="right_tool"/>
  <joint name="arm" type="revolute">
    <parent link="imu"/><child link="hand"/><origin xyz="0.1 0 0.1"/><axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="10" velocity="3"/>
  </joint>
  <link name="hand">
    <inertial><origin xyz="0.1 0 0"/><mass value="0.5"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.003" iyz="0" izz="0.003"/></inertial>
  </link>
</robot>
