<?xml version="1.0"?>
<!-- walk_in_place.xml on the ODE engine: the walking hierarchy without its hand objective, torque output
     contacts.tau (the τ of the contact_wrenches component). -->
<scenario name="walk_in_place_ode" version="1">
  <controller hierarchy="../../../configs/hrp2_walking.xml" robot="robot" acceleration="qdd" torque_output="contacts.tau"/>
  <simulation engine="ode" duration="10" period="0.005" step="0.001"/>
  <timeline>
    <set time="0.0" object="hand" parameter="active" value="false"/>
  </timeline>
  <outputs hand="r_hand" feet="r_sole l_sole" torso="torso" planned_cop="preview.cop" footsteps="preview.footsteps"
           plots="false"/>
</scenario>
