<?xml version="1.0"?>
<!-- The paper's Test 2: Test 1 (reach.xml) plus two 15 N·s pushes on the torso, parallel to the ground:
     from the right at 2.5 s (+y, the robot must step to its left) and from the front at 7 s (−x, it must
     step backward). The paper models each as an instantaneous impact (eq. 23-24), which the ideal engine
     applies as a velocity jump; in ODE each is the closest model of that impact, a single-step impulse:
     15 kN over one 1 ms ODE step at the torso frame origin (duration = the simulation step). A 150 N × 0.1 s
     pulse spreads the impact over half the remaining swing and the robot answers push 1 mostly with the
     step after (reach_push_pulse.xml, docs/push-recovery-ode.md). -->
<scenario name="reach_push" version="1">
  <controller hierarchy="../hrp2_walking.xml" robot="robot" acceleration="qdd" torque_output="contacts.tau"/>
  <simulation engine="ode" duration="15" period="0.005" step="0.001"/>
  <timeline>
    <!-- The schedule starts at 0.2 s: with its 0.2 s standing start the robot stands 0.4 s before the first
         lift-off, the authors' timing (the standing start of test_01.dat, docs/walking-preview.md §9). Then
         the pushes of Test 2 (2.5 s, 7 s) come while the left foot is in the air, as in the paper. -->
    <set time="0.0"  object="schedule" parameter="start_time" value="0.2"/>
    <set time="0.0"  object="hand" parameter="target" value="1.2 -0.85 0.9"/>
    <set time="4.6"  object="hand" parameter="target" value="2.0 -0.85 0.9"/>
    <set time="6.25" object="hand" parameter="target" value="2.0 -0.25 0.9"/>
    <set time="8.0"  object="hand" parameter="target" value="1.8 -0.45 0.9"/>
  </timeline>
  <pushes>
    <push time="2.5" body="torso" impulse="0 15 0"  duration="0.001"/>
    <push time="7.0" body="torso" impulse="-15 0 0" duration="0.001"/>
  </pushes>
  <outputs hand="r_hand" target="hand.target" feet="r_sole l_sole" torso="torso" settle_time="2.0"
           planned_cop="preview.planned_cop" footsteps="preview.next_footstep"
           footstep_plan="preview.planned_footsteps"
           missing_contacts="contacts.right_sole_missing contacts.left_sole_missing"/>
</scenario>
