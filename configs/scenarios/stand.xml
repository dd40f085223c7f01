<?xml version="1.0"?>
<!-- HRP-2 stands in half-sitting on the whole-body standing hierarchy (configs/hrp2_stand.xml: dynamics,
     friction cones, CoP limits, torso, posture) and takes a 2 N s push along x on the torso at 2 s.
     That hierarchy has no hand objective, so there is no hand target here. Measured (ideal and ODE, 3 s):
     no fall, no step, the CoP inside the support in every cycle. -->
<scenario name="stand" version="1">
  <controller hierarchy="../hrp2_stand.xml" robot="robot" acceleration="qdd" torque_output="contacts.tau"/>
  <simulation engine="ode" duration="3" period="0.005" step="0.001"/>
  <pushes>
    <push time="2.0" body="torso" impulse="2 0 0" duration="0.1"/>
  </pushes>
  <outputs hand="r_hand" feet="r_sole l_sole" torso="torso" settle_time="1.0"
           missing_contacts="contacts.right_sole_missing contacts.left_sole_missing"/>
</scenario>
