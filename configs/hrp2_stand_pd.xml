<?xml version="1.0"?>
<!-- HRP-2 standing with the simulation host's toy terms (library stride_sim_toys, sim/host/plugins):
     feet held still (and τ by least-norm-wrench inverse dynamics); right hand to a target and posture PD
     weighted on one level (a strict hand level would let the hand drag the torso over).
     No friction cone, no CoP limits, no walking: a hierarchy for exercising the host end to end. -->
<stride version="1">
  <plugins>
    <library name="stride_sim_toys"/>
  </plugins>
  <robot name="robot" description="../robots/hrp2/hrp2.robot.xml"/>
  <hierarchy>
    <level name="contacts">
      <term name="dynamics" type="toy_fixed_feet" feet="r_sole l_sole" kd="10"/>
    </level>
    <level name="objectives">
      <term name="hand" type="toy_frame_position" frame="r_hand" target="0.05 -0.36 0.51" kp="10" weight="3"/>
      <term name="posture" type="toy_posture" kp="25" kd="10" base="false"/>
    </level>
  </hierarchy>
</stride>
