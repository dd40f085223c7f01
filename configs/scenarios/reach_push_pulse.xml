<?xml version="1.0"?>
<!-- reach_push.xml (the paper's Test 2) with each 15 N·s push delivered in ODE as a 150 N × 0.1 s force
     pulse at the torso frame origin instead of a single-step impulse. The pulse lasts half of the swing that
     remains at 2.5 s (touch-down at 2.70 s): the robot stays up, but it answers push 1 mostly with the
     following right step and the left landing moves 0.9 cm only (docs/push-recovery-ode.md). The ideal
     engine ignores the duration (velocity jump, eq. 23-24). -->
<scenario name="reach_push_pulse" version="1">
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
    <push time="2.5" body="torso" impulse="0 15 0"  duration="0.1"/>
    <push time="7.0" body="torso" impulse="-15 0 0" duration="0.1"/>
  </pushes>
  <outputs hand="r_hand" target="hand.target" feet="r_sole l_sole" torso="torso" settle_time="2.0"
           planned_cop="preview.planned_cop" footsteps="preview.next_footstep"
           footstep_plan="preview.planned_footsteps"
           missing_contacts="contacts.right_sole_missing contacts.left_sole_missing"/>
</scenario>
