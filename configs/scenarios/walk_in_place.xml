<?xml version="1.0"?>
<!-- Walking in place: the walking hierarchy without its hand objective (the term `hand` is switched off at
     t = 0) and with its footstep anchor on, 10 s. The robot keeps stepping on the spot. -->
<scenario name="walk_in_place" version="1">
  <controller hierarchy="../hrp2_walking.xml" robot="robot" acceleration="qdd" torque_output="contacts.tau"/>
  <simulation engine="ode" duration="10" period="0.005" step="0.001"/>
  <timeline>
    <!-- The schedule starts at 0.2 s: with its 0.2 s standing start the robot stands 0.4 s before the first
         lift-off, the authors' timing (the standing start of test_01.dat, docs/walking-preview.md §9). Then
         the pushes of Test 2 (2.5 s, 7 s) come while the left foot is in the air, as in the paper. -->
    <set time="0.0"  object="schedule" parameter="start_time" value="0.2"/>
    <set time="0.0" object="hand" parameter="active" value="false"/>
    <!-- Nothing moves the robot: it holds its place (the anchor: the soles' midpoint at t = 0). -->
    <set time="0.0" object="anchor" parameter="active" value="true"/>
  </timeline>
  <outputs hand="r_hand" feet="r_sole l_sole" torso="torso" planned_cop="preview.planned_cop" footsteps="preview.next_footstep"
           footstep_plan="preview.planned_footsteps"
           missing_contacts="contacts.right_sole_missing contacts.left_sole_missing"/>
</scenario>
