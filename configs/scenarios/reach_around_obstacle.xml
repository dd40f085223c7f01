<?xml version="1.0"?>
<!-- Reaching behind a pole: the right-hand target (0.75, -0.30, 0.9) is out of reach at the start and
     0.2 m behind a vertical pole of radius 5 cm standing at (0.55, -0.30), between the robot and the
     target on the way the robot walks. The arm and the body must keep 3 cm from the pole (the term
     obstacle_avoidance of configs/hrp2_walking.xml, switched on here; the pole is given to the controller's
     collision model and created in the ODE world). Robot starting at the origin facing +x. -->
<scenario name="reach_around_obstacle" version="1">
  <controller hierarchy="../hrp2_walking.xml" robot="robot" acceleration="qdd" torque_output="contacts.tau"/>
  <simulation engine="ode" duration="10" period="0.005" step="0.001"/>
  <timeline>
    <!-- The schedule starts at 0.2 s, as in the other walking scenarios (reach.xml). -->
    <set time="0.0" object="schedule" parameter="start_time" value="0.2"/>
    <set time="0.0" object="obstacle_avoidance" parameter="active" value="true"/>
    <set time="0.0" object="hand" parameter="target" value="0.75 -0.30 0.9"/>
  </timeline>
  <obstacles target="collision.obstacles">
    <capsule a="0.55 -0.30 0.0" b="0.55 -0.30 1.6" radius="0.05"/>
  </obstacles>
  <outputs hand="r_hand" target="hand.target" feet="r_sole l_sole" torso="torso" settle_time="2.0"
           planned_cop="preview.planned_cop" footsteps="preview.next_footstep"
           footstep_plan="preview.planned_footsteps"
           missing_contacts="contacts.right_sole_missing contacts.left_sole_missing"
           signals="obstacle_avoidance.distance obstacle_avoidance.witness_a obstacle_avoidance.witness_b
                    obstacle_avoidance.zone self_collision.distance self_collision.witness_a
                    self_collision.witness_b self_collision.zone"/>
</scenario>
