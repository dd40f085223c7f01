<?xml version="1.0"?>
<!-- Issue 7 (gaze): the robot looks at a target that moves around it, with no walking command: the only
     objective of the hierarchy (configs/hrp2_gaze.xml) is the gaze term `gaze` (vec3 parameter `target`).
     Robot at the origin facing +x; the camera (frame `gaze`) is at about 1.45 m, every target at z = 1.3 m,
     2 m from the origin, at the azimuths (from +x, counter-clockwise) given below. The head yaw reaches
     ±45°, the chest yaw ±45°: targets within ±90° of the base are reachable by the upper body alone; the
     targets at ±150° are behind the shoulders: the robot must turn its base and step. -->
<scenario name="gaze_follow" version="1">
  <controller hierarchy="../hrp2_gaze.xml" robot="robot" acceleration="qdd" torque_output="contacts.tau"/>
  <simulation engine="ode" duration="25" period="0.005" step="0.001"/>
  <timeline>
    <set time="0.0"  object="gaze" parameter="target" value="2.0 0.0 1.3"/>      <!--    0°: ahead -->
    <set time="1.0"  object="gaze" parameter="target" value="1.532 1.286 1.3"/>  <!--  +40°: head -->
    <set time="4.0"  object="gaze" parameter="target" value="0.684 -1.879 1.3"/> <!--  -70°: head and chest -->
    <set time="7.0"  object="gaze" parameter="target" value="1.879 0.684 1.3"/>  <!--  +20° -->
    <set time="10.0" object="gaze" parameter="target" value="-1.732 1.0 1.3"/>   <!-- +150°: behind the left shoulder -->
    <set time="16.0" object="gaze" parameter="target" value="-1.732 -1.0 1.3"/>  <!-- -150°: behind the right shoulder -->
    <set time="22.0" object="gaze" parameter="target" value="1.732 -1.0 1.3"/>  <!--  -30°: behind the left shoulder again (the robot faces about 190°) -->
  </timeline>
  <outputs hand="gaze" target="gaze.target" feet="r_sole l_sole" torso="torso" planned_cop="preview.planned_cop"
           footsteps="preview.next_footstep" signals="gaze.angle_error"/>
</scenario>
