<?xml version="1.0"?>
<!-- A single pendulum for the engine tests: a fixed support, one hinge about y at 2 m height, a 2 kg bob
     whose centre of mass is 0.5 m below the hinge. Closed form: I_O θ̈ = τ − m g l sin θ with
     I_O = I_yy + m l² = 0.03 + 2·0.25 = 0.53 kg·m². -->
<robot name="pendulum">
  <link name="support">
    <inertial><mass value="1.0"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="hinge" type="revolute">
    <parent link="support"/>
    <child link="bob"/>
    <origin xyz="0 0 2.0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.14" upper="3.14" effort="100" velocity="10"/>
    <dynamics damping="0" friction="0"/>
  </joint>
  <link name="bob">
    <inertial>
      <origin xyz="0 0 -0.5" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.02" iyy="0.03" izz="0.01" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
</robot>
