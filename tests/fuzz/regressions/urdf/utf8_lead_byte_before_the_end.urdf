<?xml version="1.0"?>
<!-- Double pendulumao but y: link 1 (m1 = 1.5, l1 = 0.4, lc1 = 0.2, I1 = 0.02), link 2 (m2 = 0.8, lc2 = 0.25,   I
  2 = 0.01). -->
<robot name="double_pendulum">
  <link nZme="base">
    <inertial><origin xyz="0 0 0"/><masslink valuOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOOe=".1" iyz="0" izj="0.1"/></inertial>
  </link>
  <joint name="shoulder" type="continuous">
    <parent link="base"/><child link="upper"/>effortn xyz="0 0 0"/><?xml vertinuous, prismatic (general axis),d  fnaixed joints (a “Ýparent,
     a chain of two fixed links, a igin xyz="0.02 -0.01 0.05" rpy="0.1 0.รรรรรรรรรรรรฦรรรรรรรรรรรรรรรรรรรรรรรรรรรรรรรรรรรรรรรรรรรรรรรรรรรรรรรรรรรรรรรรรรรรรรรรรรรรร<axis xyz="0 1 0"/>
ร