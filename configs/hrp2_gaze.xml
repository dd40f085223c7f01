<?xml version="1.0"?>
<!--
  HRP-2 walking with a head gaze task instead of the hand target (issue 7): the thesis's 5-level walking
  hierarchy (hrp2_walking.xml) with a level `gaze` between the orientations and the objectives: the gaze is
  above the posture and below everything that keeps the robot walking (an unreachable gaze target must
  not tilt the torso or swing the free leg to twist the base). The torso is kept upright with its yaw
  free (axis_direction) instead of held at its initial orientation.
  When the head joints saturate, the gaze turns the chest and the base; the footsteps follow the torso's
  yaw through the preview's predetermined headings (point_mass_preview heading_frame, an extension of the
  paper's fixed footstep orientation: docs/walking-preview.md §11). See docs/gaze.md.
-->
<stride version="1">
  <include file="hrp2_walking_components.xml"/>
  <include file="hrp2_collision.xml"/>
  <plugins>
    <library name="stride_gaze"/>
  </plugins>
  <!-- Footsteps turn toward the torso's yaw, at most 0.3 rad from one footstep to the next. -->
  <override name="preview" heading_frame="torso" max_step_turn="0.3"/>

  <solver max_iterations="200"/>

  <hierarchy>
    <level name="bounds">
      <term name="joint_limits" type="joint_acceleration_limits" horizon="0.1" max_acceleration="50"/>
      <term name="friction_cone" type="friction_cone" contacts="contacts"/>
      <term name="footstep_bounds" type="footstep_bounds"/>
      <term name="cop_bounds" type="cop_bounds"/>
    </level>

    <level name="whole_body">
      <term name="dynamics" type="newton_euler" contacts="contacts"/>
      <term name="torque_limits" type="joint_torque_limits" contacts="contacts"/>
      <term name="contact" type="contact_maintenance" contacts="contacts"/>
      <term name="wrench_limits" type="contact_wrench_limits" contacts="contacts" cop_margin="0.01"/>
      <term name="com_height" type="com_height" kp="100" kd="20"/>
      <term name="com_coupling" type="com_coupling" variable="com_acc"/>
      <term name="swing_foot" type="swing_foot_coupling"/>
    </level>

    <!-- Self-collision of the right arm with the trunk and the right leg, as in hrp2_walking.xml
         (docs/collision.md). -->
    <level name="collision">
      <term name="self_collision" type="collision_avoidance" margin="0.01" influence="0.05" approach_speed="0.2"
            pairs="RARM_LINK2,RARM_LINK3,RARM_LINK4,RARM_LINK5,RARM_LINK6:CHEST_LINK1,BODY,RLEG_LINK2,RLEG_LINK3"/>
    </level>

    <level name="capturability">
      <term name="capturability" type="capturability"/>
    </level>

    <level name="orientations">
      <!-- The torso kept upright (its z axis vertical, 2 rows) instead of held at its initial orientation
           (3 rows in hrp2_walking.xml): its yaw is left to the gaze. -->
      <term name="torso" type="axis_direction" frame="torso" axis="0 0 1" direction="0 0 1" kp="25" kd="10"/>
      <term name="swing_foot_orientation" type="swing_foot_orientation" kp="100" kd="20"/>
    </level>

    <!-- The camera frame `gaze` (x = optical axis) toward the target: 2 rows, PD with the desired rate of
         the angle error bounded (a far target is turned to at 1.5 rad/s, not with a 25 rad/s² kick). -->
    <level name="gaze">
      <term name="gaze" type="gaze" frame="gaze" axis="1 0 0" target="2 0 1.3" kp="25" kd="10" max_velocity="1.5"/>
    </level>

    <level name="objectives">
      <!-- As hrp2_walking.xml, plus: the head is soft (kp 1) so that it takes the gaze first, and the hip
           yaws are stiff (kp 10) so that the base turns with the feet rather than twisting the legs. -->
      <term name="posture" type="joint_pd" kp="10" kd="6.32"
            kp_groups="RLEG_=0 LLEG_=0 RARM_=0 HEAD_=1 RLEG_JOINT0=10 LLEG_JOINT0=10"
            kd_groups="RLEG_=2 LLEG_=2 RARM_=2 HEAD_=2 RLEG_JOINT0=6.32 LLEG_JOINT0=6.32" weight="0.1"/>
      <term name="swing_foot_jerk" type="swing_foot_jerk" weight="0.01"/>
      <term name="cop_centering" type="cop_centering" weight="12.247"/>
      <term name="cop_velocity" type="cop_velocity" weight="0.2236"/>
      <!-- The robot's place, as in hrp2_walking.xml (walk_in_place switches it on). -->
      <term name="anchor" type="footstep_anchor" weight="20" active="false"/>
      <term name="wrenches" type="wrench_regularization" weight="1e-3"/>
    </level>
  </hierarchy>
</stride>
