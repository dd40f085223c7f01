<?xml version="1.0"?>
<!-- Wider landing regions against the paper's footstep box (docs/balance.md, "Wider landing regions"): the
     coarse map's axes (push_map_coarse.xml) walking in place with the paper's box (`base`), with the box
     the legs reach (`wide`: hrp2_walking_wide_steps.xml) and with both extensions together
     (`wide_adaptive`: wider box and step-timing adaptation), and the last two without eq. 9's joint
     acceleration clip (`unclipped`, `wide_adaptive_unclipped`: max_acceleration inf, the term's own
     default; the shipped hierarchy clips at 100 rad/s²). J* of each variant from its own model. -->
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
    <variant name="unclipped"><set object="joint_limits" parameter="max_acceleration" value="inf"/></variant>
    <variant name="wide_adaptive_unclipped" hierarchy="../hrp2_walking_wide_steps_adaptive.xml">
      <set object="joint_limits" parameter="max_acceleration" value="inf"/>
    </variant>
  </variants>
  <run after_push="4" settle_window="1.6"/>
</sweep>
