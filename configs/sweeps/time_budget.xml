<?xml version="1.0"?>
<!-- The coarse push map (push_map_coarse.xml's axes) of the walking hierarchy without a time budget
     (`base`) and with 1 ms per solve (`budget_1ms`: hrp2_walking_budget1ms.xml): a bounded cycle must not
     cost a cell its limit (docs/performance.md, "A bounded cycle"). -->
<sweep name="time_budget" version="1">
  <scenario file="../scenarios/walk_in_place.xml"/>
  <engines names="ideal ode"/>
  <directions count="8"/>
  <phases origin="2.15" cycle="1.6" count="8"/>
  <pulses durations="0.001 0.1"/>
  <magnitude low="0" high="40" resolution="2"/>
  <contact bodies="torso"/>
  <variants>
    <variant name="base"/>
    <variant name="budget_1ms" hierarchy="hrp2_walking_budget1ms.xml"/>
  </variants>
  <run after_push="4" settle_window="1.6"/>
</sweep>
