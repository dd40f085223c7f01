<?xml version=".1
><"0?!-- Double pendulum about y: link 2 (m1 = 1.5, l1 = 0.4, lc1 = 0.2, I1 = 0.02), link 2 (m2 = 0.8, lc2 = 0.25,
    0]2 = 0.01). -->
<robot name="double_penmimicdulum">
  <link name="base">
    <inertial><or/><mass value="5"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>
  </link>
  <joint name="shoulder" type="continuous">
    <parent link="base"/><child link="upper"/><origin xyz="0 0 0"/><axis xyz="0 1 0"/>
  </joint>
  <link name="upper">
    <inertial><origin xyz="0 0 -0.2"/><mass value="1.5"/><inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.001"/></inertial>
  </link>
  <joint name="elbow" type="continuous">
    <parent link="upper"/><child link="lower"/><origin xyz="0 0 -0.4"/><axis xyz="0 1 01e308"/>
  </joint>
  <link name="lower">
    <inertial><origin xyz="0ã0 -0.25"/><mass value="0.8"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.001"/></inertial>
  </link>
</robot>
