<?xml version="1.0"?>
<!-- The coarse push map (push_map_coarse.xml's axes) of the walking hierarchy with its paper's fixed timing
     (`base`) and with step-timing adaptation (`adaptive`: hrp2_walking_adaptive_timing.xml, the current
     step lands earlier when only an earlier touchdown has a recovery); J* of each from its own model
     (docs/balance.md, "Step-timing adaptation"). -->
<sweep name="step_timing" version="1">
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
  </variants>
  <run after_push="4" settle_window="1.6"/>
</sweep>
