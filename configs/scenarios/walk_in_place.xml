<?xml version="1.0"?>
<!-- Walking in place: the walking hierarchy without its hand objective (the term `hand` is switched off at
     t = 0), 10 s. The robot keeps stepping on the spot; the drift of its feet measures the walking. -->
<scenario name="walk_in_place" version="1">
  <controller hierarchy="../hrp2_walking.xml" robot="robot" acceleration="qdd" torque_output="contacts.tau"/>
  <simulation engine="ode" duration="10" period="0.005" step="0.001"/>
  <timeline>
    <set time="0.0" object="hand" parameter="active" value="false"/>
  </timeline>
  <outputs hand="r_hand" feet="r_sole l_sole" torso="torso" planned_cop="preview.planned_cop" footsteps="preview.next_footstep"
           footstep_plan="preview.planned_footsteps"/>
</scenario>
