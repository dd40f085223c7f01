<?xml version="1.0"?>
<robot_description name="hrp2" version="1">
  <urdf file="hrp2.urdf"/>
  <contacts>
    <surface name="right_sole" frame="r_sole" link="RLEG_LINK5">
      <rectangle x_min="-0.100" x_max="0.130" y_min="-0.075" y_max="0.056"/>
    </surface>
  </contacts>
  <posture name="bent" default="true">
    <base xyz="0 0 0.6" quaternion_xyzw="0 0 0 1"/>
    <joint name="RLEG_JOINT3" q="0.5"/>
    <joint name="LLEG_JOINT3" q="0.5"/>
  </posture>
  <controller_defaults>
    <contact_friction force="0.3" torsional="0.1"/>
    <com_height value="0.8"/>
  </controller_defaults>
</robot_description>
