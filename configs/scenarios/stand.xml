<?xml version="1.0"?>
<!-- HRP-2 stands on the toy hierarchy (configs/hrp2_stand_pd.xml), moves its right hand between two
     reachable targets, and takes a small push: exercises the host, the engines, the timeline and the
     pushes without the walking plugins. -->
<scenario name="stand" version="1">
  <controller hierarchy="../hrp2_stand_pd.xml" robot="robot" acceleration="qdd" torque_output="dynamics.tau"/>
  <simulation engine="ode" duration="3" period="0.005" step="0.001"/>
  <timeline>
    <set time="0.0" object="hand" parameter="target" value="0.10 -0.36 0.55"/>
    <set time="1.5" object="hand" parameter="target" value="0.12 -0.32 0.58"/>
  </timeline>
  <pushes>
    <push time="2.0" body="torso" impulse="2 0 0" duration="0.1"/>
  </pushes>
  <outputs hand="r_hand" target="hand.target" feet="r_sole l_sole" torso="torso" settle_time="1.0"/>
</scenario>
