<?xml version="1.0"?>
<!-- Standing on the whole-body hierarchy configs/hrp2_stand.xml (no walking preview) on the ODE engine. -->
<scenario name="stand_ode" version="1">
  <controller hierarchy="../../../configs/hrp2_stand.xml" robot="robot" acceleration="qdd" torque_output="contacts.tau"/>
  <simulation engine="ode" duration="5" period="0.005" step="0.001"/>
  <outputs feet="r_sole l_sole" torso="torso" plots="false"/>
</scenario>
