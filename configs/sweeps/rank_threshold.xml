<?xml version="1.0"?>
<!-- The coarse push map (push_map_coarse.xml's axes) of the walking hierarchy with the solver's QR rank
     threshold at its default, 1e-14 (`base`), and at 1e-12 (`rank_1e-12`: hrp2_walking_rank1e-12.xml):
     what the rank decisions of the push cycles change in the robot's answer (docs/performance.md, "The rank
     threshold after a push"). -->
<sweep name="rank_threshold" version="1">
  <scenario file="../scenarios/walk_in_place.xml"/>
  <engines names="ideal ode"/>
  <directions count="8"/>
  <phases origin="2.15" cycle="1.6" count="8"/>
  <pulses durations="0.001 0.1"/>
  <magnitude low="0" high="40" resolution="2"/>
  <contact bodies="torso"/>
  <variants>
    <variant name="base"/>
    <variant name="rank_1e-12" hierarchy="hrp2_walking_rank1e-12.xml"/>
  </variants>
  <run after_push="4" settle_window="1.6"/>
</sweep>
