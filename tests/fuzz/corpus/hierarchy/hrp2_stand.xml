<?xml version="1.0"?>
<!--
  HRP-2 standing in double support, whole-body inverse dynamics only (no walking preview).
  Three strict levels, highest priority first:
    bounds      simple bounds: lambda >= 0 (eq. 5) and the joint position limits as acceleration bounds (eq. 9)
    whole_body  dynamics (eq. 2), torsion and CoP in the soles (eq. 6-7), soles fixed (eq. 8), CoM height
    objectives  torso orientation (eq. 18), a joint PD toward half-sitting (eq. 19), least contact wrenches
  Check it: build/bin/stride-check configs/hrp2_stand.xml
-->
<stride version="1">
  <plugins>
    <library name="stride_wholebody"/>
  </plugins>

  <robot name="robot" description="../robots/hrp2/hrp2.robot.xml" posture="half_sitting"/>

  <components>
    <!-- No walking schedule: both soles of the robot description stay in support (with the walking family,
         schedule="schedule" names its step_schedule instead). mu = 0.3, gamma = 0.1 m: the robot
         description's <contact_friction>. -->
    <component name="contacts" type="contact_wrenches" surfaces="both" friction="0.3" torsional="0.1"/>
  </components>

  <solver max_iterations="200"/>
  <failure policy="safe" critical_levels="2" tolerance="1e-6"/>

  <hierarchy>
    <level name="bounds">
      <term name="friction_cone" type="friction_cone" contacts="contacts"/>
      <!-- T = 0.1 s (one preview sample); a_max = 50 rad/s^2 as in the published problem snapshot. -->
      <term name="joint_limits" type="joint_acceleration_limits" horizon="0.1" max_acceleration="50"/>
    </level>
    <level name="whole_body">
      <term name="dynamics" type="newton_euler" contacts="contacts"/>
      <term name="wrench_limits" type="contact_wrench_limits" contacts="contacts"/>
      <term name="feet" type="contact_maintenance" contacts="contacts"/>
      <!-- Reference = the description's CoM height (0.8145 m); kp = 100, kd = 20: critically damped. -->
      <term name="com_height" type="com_height" kp="100" kd="20"/>
    </level>
    <level name="objectives">
      <!-- Keep the torso as it starts (upright in half-sitting); critically damped, stiffer than the posture
           so the trunk does not lean when the arms move. -->
      <term name="torso" type="frame_orientation" frame="torso" kp="25" kd="10"/>
      <!-- Half-sitting posture; kp = 10 with critical damping kd = 2 sqrt(10). Weight 0.3: the 30 joint rows
           (rad/s^2) should not outweigh the 3 torso rows. -->
      <term name="posture" type="joint_pd" kp="10" kd="6.3246" weight="0.3"/>
      <!-- The motion fixes only 6 of the 14 wrench variables (eq. 2): without this term the other 8 (internal
           forces between the feet) would be arbitrary, e.g. feet pulled apart at the edge of the friction cone.
           Weight 1e-3: the wrench rows are in N (about 75 per edge), the posture rows in rad/s^2, so it chooses
           among the wrenches without bending the motion; at 1e-2 its pull of the CoPs toward the ankles
           already moves the CoM (0.6 mm in 1 s standing, against 0.03 mm at 1e-3). -->
      <term name="wrenches" type="wrench_regularization" weight="1e-3"/>
    </level>
  </hierarchy>
</stride>
