<?xml version="1.0"?>
<!-- One right-hand target held for 10 s: the walking hierarchy walks toward it while it is out of reach and
     keeps stepping in place once there (the footstep anchor off). The target is the study's (e.g.
     plugins/walking/tools/hand_accuracy.py sets hand.target at t = 0); the default is Test 1's first
     target. Robot starting at the origin facing +x. -->
<scenario name="reach_target" version="1">
  <controller hierarchy="../hrp2_walking.xml" robot="robot" acceleration="qdd" torque_output="contacts.tau"/>
  <simulation engine="ode" duration="10" period="0.005" step="0.001"/>
  <timeline>
    <!-- The schedule starts at 0.2 s, as in the other walking scenarios (reach.xml). -->
    <set time="0.0" object="schedule" parameter="start_time" value="0.2"/>
    <set time="0.0" object="hand" parameter="target" value="1.2 -0.85 0.9"/>
  </timeline>
  <outputs hand="r_hand" target="hand.target" feet="r_sole l_sole" torso="torso" settle_time="2.0"
           planned_cop="preview.planned_cop" footsteps="preview.next_footstep"
           footstep_plan="preview.planned_footsteps"/>
</scenario>
