<?xml version="1.0"?>
<!-- Wider landing regions against the paper's footstep box (docs/balance.md, "Wider landing regions"): the
     coarse map's axes (push_map_coarse.xml) walking in place with the paper's box (`base`), with step-timing
     adaptation (`adaptive`), with the box the legs reach (`wide`: hrp2_walking_wide_steps.xml) and with
     both (`wide_adaptive`); then eq. 9's joint acceleration clip, 100 rad/s² in the shipped hierarchy, at
     200 rad/s² (`clip200`, `wide_adaptive_clip200`) and off (`wide_adaptive_unclipped`: inf, the term's
     own default). J* of each variant from its own model. -->
<sweep name="wide_steps" version="1">
  <scenario file="../scenarios/walk_in_place.xml"/>
  <engines names="ideal ode"/>
  <directions count="8"/>
  <phases origin="2.15" cycle="1.6" count="8"/>
  <pulses durations="0.001 0.1"/>
  <magnitude low="0" high="40" resolution="2"/>
  <contact bodies="torso"/>
  <variants>
    <variant name="base"/>
    <variant name="adaptive" hierarchy="../hrp2_walking_adaptive_timing.xml"/>
    <variant name="wide" hierarchy="../hrp2_walking_wide_steps.xml"/>
    <variant name="wide_adaptive" hierarchy="../hrp2_walking_wide_steps_adaptive.xml"/>
    <variant name="clip200"><set object="joint_limits" parameter="max_acceleration" value="200"/></variant>
    <variant name="wide_adaptive_clip200" hierarchy="../hrp2_walking_wide_steps_adaptive.xml">
      <set object="joint_limits" parameter="max_acceleration" value="200"/>
    </variant>
    <variant name="wide_adaptive_unclipped" hierarchy="../hrp2_walking_wide_steps_adaptive.xml">
      <set object="joint_limits" parameter="max_acceleration" value="inf"/>
    </variant>
  </variants>
  <run after_push="4" settle_window="1.6"/>
</sweep>
