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
