<?xml version="1.0"?>
<!--
  HRP-2 walking with a right-hand target: the paper's 3 levels (Sherikov, Dimitrov, Wieber, Humanoids 2014):
  (1) eq. 2, 5-9, 11, 12, 15, 16 — (2) capturability eq. 14 — (3) weighted objectives eq. 17-22.
  The bounds share the first level with general rows, so they reach the solver as rows e_jᵀ x.
-->
<stride version="1">
  <include file="part1.xml"/>

  <!-- The bounds as general rows need more active-set changes at a cold start than the 5-level file
       (the largest cold start of the shipped scenarios: docs/hqp-solver.md, "Degenerate problems"). -->
  <solver max_iterations="1000"/>

  <hierarchy>
    <!-- The terms and their parameters are those of hrp2_walking.xml (without its collision level, which
         the paper does not have); only the levels differ. -->
    <level name="constraints">
      <!-- a_max 100 rad/s², as hrp2_walking.xml (the snapshot's 50 keeps the chest pitch from braking
           after the 15 N·s push at 7 s of reach_push; on ODE the robot falls at 7.1 s with it). -->
      <term name="joint_limits" type="joint_acceleration_limits" horizon="0.1" max_acceleration="100"/>
      <term name="friction_cone" type="friction_cone" contacts="contacts"/>
      <term name="footstep_bounds" type="footstep_bounds"/>
      <term name="cop_bounds" type="cop_bounds"/>
      <term name="dynamics" type="newton_euler" contacts="contacts"/>
      <term name="torque_limits" type="joint_torque_limits" contacts="contacts"/>
      <term name="contact" type="contact_maintenance" contacts="contacts"/>
      <!-- the CoP kept 1 cm inside the sole's edges, as hrp2_walking.xml (docs/sim.md, ODE results) -->
      <term name="wrench_limits" type="contact_wrench_limits" contacts="contacts" cop_margin="0.01"/>
      <term name="com_height" type="com_height" kp="100" kd="20"/>
      <term name="com_coupling" type="com_coupling" variable="com_acc"/>
      <term name="swing_foot" type="swing_foot_coupling"/>
    </level>

    <level name="capturability">
      <term name="capturability" type="capturability"/>
    </level>

    <!-- Weights as in hrp2_walking.xml; the orientations (eq. 18) are objectives here, as in the paper. -->
    <level name="objectives">
      <term name="torso" type="frame_orientation" frame="torso" kp="25" kd="20" weight="1"/>
      <term name="swing_foot_orientation" type="swing_foot_orientation" kp="100" kd="20" weight="1"/>
      <term name="hand" type="frame_position" frame="r_hand" target="0.45 -0.25 0.85" kp="25" kd="10"
            max_velocity="0.5" weight="1.0"/>
      <term name="posture" type="joint_pd" kp="10" kd="6.32" kp_groups="RLEG_=0 LLEG_=0 RARM_=0"
            kd_groups="RLEG_=2 LLEG_=2 RARM_=2" weight="0.1"/>
      <term name="swing_foot_jerk" type="swing_foot_jerk" weight="0.01"/>
      <term name="cop_centering" type="cop_centering" weight="12.247"/>
      <term name="cop_velocity" type="cop_velocity" weight="0.2236"/>
      <!-- The robot's place, as in hrp2_walking.xml (walk_in_place switches it on). -->
      <term name="anchor" type="footstep_anchor" weight="20" active="false"/>
      <!-- The last level leaves the internal forces between the feet in double support free (8 wrench
           variables); least cone coefficients and moments at 1e-3 pick them without bending the motion. -->
      <term name="wrenches" type="wrench_regularization" weight="1e-3"/>
    </level>
  </hierarchy>
</stride>
<!--next-file-->
<?xml version="1.0"?>
<!--
  HRP-2 walking controller: the robot, the plugin libraries and the shared components. Included by
  hrp2_walking.xml (thesis, 5 levels) and hrp2_walking_3level.xml (paper, 3 levels).
  Published setting (docs/walking-plugins.md): 0.8 s steps with 0.1 s double support, N = 16 samples of
  0.1 s (1.6 s = two steps), CoP box 0.0686 x 0.029 m (half sizes, from the LexLS snapshot), footstep box
  x in [-0.2, 0.2] m, lateral distance in [0.19, 0.30] m, friction 0.3 (force) / 0.05 m (torsion, half the
  published 0.1: see the contacts component).
-->
<stride version="1">
  <plugins>
    <library name="stride_walking"/>
    <library name="stride_wholebody"/>
  </plugins>

  <robot name="robot" description="../robots/hrp2/hrp2.robot.xml" posture="half_sitting"/>

  <components>
    <component name="schedule" type="step_schedule" step_duration="0.8" double_support="0.1" start_delay="0.2"
               first_swing="left" samples="16" sampling_period="0.1" sampling_policy="shrink_first_interval"/>
    <component name="preview" type="point_mass_preview" schedule="schedule"
               cop_half_length="0.0686" cop_half_width="0.029" cop_double_half_width="0.124"
               step_x_min="-0.2" step_x_max="0.2" step_lateral_min="0.19" step_lateral_max="0.30"
               step_height="0.07" touchdown_freeze="0.05"/>
    <!-- torsional 0.05 m, half the published 0.1: a sole standing on its four corners (ODE, μ 0.9) resists at
         most ≈ 0.9 × 0.13 m × f_z ≈ 0.12 f_z about its centre, less with a tangential load or an off-centre CoP;
         at 0.1 the stance sole of gaze_follow spins on ODE while the upper body turns (docs/sim.md). -->
    <component name="contacts" type="contact_wrenches" schedule="schedule" friction="0.3" torsional="0.05"/>
  </components>

  <failure policy="last" critical_levels="2" tolerance="1e-6"/>
</stride>
