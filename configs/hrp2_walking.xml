<?xml version="1.0"?>
<!--
  HRP-2 walking with a right-hand target: the thesis's 5-level hierarchy (A. Sherikov, PhD thesis, ch. 6;
  the LexLS snapshot test_01.dat). One problem per 5 ms cycle over q̈, the contact wrenches and the
  point-mass preview (c̈₀, ẑ, Δp̂). See docs/walking-plugins.md. Levels 2 (self-collision of the right arm)
  and 5 (the scenario's obstacles; docs/collision.md) are additions to the thesis's levels.
-->
<stride version="1">
  <include file="hrp2_walking_components.xml"/>
  <include file="hrp2_collision.xml"/>

  <solver max_iterations="200"/>

  <hierarchy>
    <!-- 0: simple bounds only, so that the solver treats them as bounds (fixed variables, cheap). -->
    <level name="bounds">
      <!-- eq. 9; a_max 100 rad/s² (the snapshot's 50 keeps the chest pitch from braking after the 15 N·s push
           on the torso at 7 s of reach_push: it saturates at -50 while the torso tilts past 28°, both engines). -->
      <term name="joint_limits" type="joint_acceleration_limits" horizon="0.1" max_acceleration="100"/>
      <term name="friction_cone" type="friction_cone" contacts="contacts"/>
      <term name="footstep_bounds" type="footstep_bounds"/>
      <term name="cop_bounds" type="cop_bounds"/>
    </level>

    <!-- 1: whole-body dynamics and the couplings with the preview (eq. 2, 6-8, 15, 16). -->
    <level name="whole_body">
      <term name="dynamics" type="newton_euler" contacts="contacts"/>
      <term name="torque_limits" type="joint_torque_limits" contacts="contacts"/>
      <term name="contact" type="contact_maintenance" contacts="contacts"/>
      <!-- eq. 6-7 with the CoP kept 1 cm inside the sole's edges (docs/sim.md, ODE results). -->
      <term name="wrench_limits" type="contact_wrench_limits" contacts="contacts" cop_margin="0.01"/>
      <term name="com_height" type="com_height" kp="100" kd="20"/>
      <term name="com_coupling" type="com_coupling" variable="com_acc"/>
      <term name="swing_foot" type="swing_foot_coupling"/>
    </level>

    <!-- 2: self-collision (docs/collision.md, not in the thesis): velocity dampers on the distances between
         the right arm and the trunk and right leg. Below the whole body, so that the dynamics and contacts
         hold when a damper cannot; above the walking objectives. -->
    <level name="collision">
      <term name="self_collision" type="collision_avoidance" margin="0.01" influence="0.05" approach_speed="0.2"
            pairs="RARM_LINK2,RARM_LINK3,RARM_LINK4,RARM_LINK5,RARM_LINK6:CHEST_LINK1,BODY,RLEG_LINK2,RLEG_LINK3"/>
    </level>

    <!-- 3: terminal capturability of the preview (eq. 14); on its own level: when a push makes it
         infeasible, the whole body above stays satisfied. -->
    <level name="capturability">
      <term name="capturability" type="capturability"/>
    </level>

    <!-- 4: orientations above the objectives, so that the swing foot does not land tilted after a push. -->
    <level name="orientations">
      <!-- kd 20 (overdamped, ζ = 2): the 15 N s pushes of Test 2 give the torso ≈ 6 rad/s (eq. 23-24); at
           kd 10 (critical) it swings to 28° before it stops, at kd 20 to 25° (docs/results.md). -->
      <term name="torso" type="frame_orientation" frame="torso" kp="25" kd="20"/>
      <term name="swing_foot_orientation" type="swing_foot_orientation" kp="100" kd="20"/>
    </level>

    <!-- 5: the scenario's obstacles (docs/collision.md, "Which level"): the listed links against them,
         switched on by scenarios that have obstacles. Below balance and posture: an obstacle the walk
         cannot keep clear of (perceived inside the body, or where the chest must swing) is kept away as far
         as they allow, instead of tilting the torso until the robot falls; above the hand and posture
         objectives, which go around it. -->
    <level name="obstacles">
      <term name="obstacle_avoidance" type="collision_avoidance" active="false" margin="0.03" influence="0.15"
            approach_speed="0.3"
            obstacle_links="RARM_LINK0,RARM_LINK2,RARM_LINK3,RARM_LINK4,RARM_LINK5,RARM_LINK6,CHEST_LINK1,BODY,RLEG_LINK2,RLEG_LINK3,LLEG_LINK2,LLEG_LINK3,RLEG_LINK5,LLEG_LINK5"/>
    </level>

    <!-- 6: weighted objectives. A row of weight w contributes w² · violation². CoP centering must dominate
         this level (thesis ch. 6): otherwise the hand pulls the CoP to the front edges of the soles. -->
    <level name="objectives">
      <!-- eq. 17. Weight 1: the hand wins against posture, loses against CoP centering (√150 on 2N rows).
           At 0.5 the hand stayed 2-4 cm short of Test 1's first target while stepping in place. -->
      <term name="hand" type="frame_position" frame="r_hand" target="0.45 -0.25 0.85" kp="25" kd="10"
            max_velocity="0.5" weight="1.0"/>
      <!-- eq. 19: kp = 0 for the legs and the right arm (damping only), critically damped elsewhere.
           Weight 0.1: regularises the redundant joints without competing with the walking objectives. -->
      <term name="posture" type="joint_pd" kp="10" kd="6.32" kp_groups="RLEG_=0 LLEG_=0 RARM_=0"
            kd_groups="RLEG_=2 LLEG_=2 RARM_=2" weight="0.1"/>
      <!-- eq. 20: the jerk is O(10 m/s³) during a step; weight 0.01 smooths the landing-point adaptation
           without freezing it. -->
      <term name="swing_foot_jerk" type="swing_foot_jerk" weight="0.01"/>
      <!-- eq. 21: humoto wpg04's CoP-position gain √150. -->
      <term name="cop_centering" type="cop_centering" weight="12.247"/>
      <!-- eq. 22: humoto wpg04's CoP-velocity gain √0.05. -->
      <term name="cop_velocity" type="cop_velocity" weight="0.2236"/>
      <!-- Holds the robot's place where no task moves it (walk_in_place switches it on): the midpoints of
           consecutive previewed footsteps at the soles' midpoint of its first cycle. Weight 20: 60 s of walking in
           place drift 1 cm (25 cm without, 2 cm at 10, 0.3 cm at 40), push limits unchanged (docs/balance.md). -->
      <term name="anchor" type="footstep_anchor" weight="20" active="false"/>
      <!-- The last level leaves the internal forces between the feet in double support free (8 wrench
           variables); least cone coefficients and moments at 1e-3 pick them without bending the motion. -->
      <term name="wrenches" type="wrench_regularization" weight="1e-3"/>
    </level>
  </hierarchy>
</stride>
