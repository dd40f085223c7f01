<?xml version="1.0"?>
<!-- The paper's Test 1 (Sherikov, Dimitrov, Wieber 2014, thesis ch. 6): the right-hand target is out of
     reach at the start, so the robot walks; the target moves at 4.6, 6.25 and 8 s. Positions read off the
     thesis's top view (±5 cm), robot starting at the origin facing +x. Height: 0.9 m for every target,
     a height the right hand reaches while standing upright: in half-sitting the right shoulder is at
     z = 1.15 m and the arm (shoulder to r_hand) is 0.66 m long, so z = 0.9 m is within reach up to 0.61 m
     horizontally from the shoulder (the hanging hand is at z = 0.51 m).
     Hierarchy: the thesis's 5-level walking hierarchy, its hand objective is the term `hand` (vec3
     parameter `target`). -->
<scenario name="reach" version="1">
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
  <outputs hand="r_hand" target="hand.target" feet="r_sole l_sole" torso="torso" settle_time="2.0"
           planned_cop="preview.planned_cop" footsteps="preview.next_footstep"
           footstep_plan="preview.planned_footsteps"
           missing_contacts="contacts.right_sole_missing contacts.left_sole_missing"/>
</scenario>
