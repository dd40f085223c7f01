<?xml version="1.0"?>
<!-- Steps on demand against walking in place (docs/balance.md, "Steps on demand"): the coarse map's
     directions, pulses and magnitudes (push_map_coarse.xml) on a robot that stands until a push needs a
     step (`on_demand`: hrp2_walking_on_demand.xml) and the same with step-timing adaptation
     (`on_demand_adaptive`). Standing does not depend on the moment of the push: two moments of the
     coarse map (2.15 s and 2.95 s) instead of eight. Walking in place on the same axes: step_timing.xml
     (variant `base`). J* of each variant from its own model. -->
<sweep name="on_demand" version="1">
  <scenario file="../scenarios/walk_in_place.xml"/>
  <engines names="ideal ode"/>
  <directions count="8"/>
  <phases origin="2.15" cycle="1.6" count="2"/>
  <pulses durations="0.001 0.1"/>
  <magnitude low="0" high="40" resolution="2"/>
  <contact bodies="torso"/>
  <variants>
    <variant name="on_demand" hierarchy="../hrp2_walking_on_demand.xml"/>
    <variant name="on_demand_adaptive" hierarchy="../hrp2_walking_on_demand_adaptive.xml"/>
  </variants>
  <run after_push="4" settle_window="1.6"/>
</sweep>
