<?xml version="1.0"?>
<!-- Wider landing regions against the paper's footstep box (docs/balance.md, "Wider landing regions"): the
     coarse map's axes (push_map_coarse.xml) walking in place with the paper's box (`base`), with the box
     the legs reach (`wide`: hrp2_walking_wide_steps.xml) and with both extensions together
     (`wide_adaptive`: wider box and step-timing adaptation). J* of each variant from its own model. -->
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
  </variants>
  <run after_push="4" settle_window="1.6"/>
</sweep>
