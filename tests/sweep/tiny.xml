<?xml version="1.0"?>
<!-- The test suite's sweep: 2 directions × 2 phases × 1 impulse, a grid of 2 magnitudes (one survived, one
     fallen in every cell), on the ideal engine: 8 runs of about 7 s simulated. -->
<sweep name="tiny" version="1">
  <scenario file="../../configs/scenarios/walk_in_place.xml"/>
  <engines names="ideal"/>
  <directions degrees="0 90"/>
  <phases origin="1.25" cycle="1.6" count="2"/>
  <pulses durations="0.001"/>
  <magnitude values="5 60"/>
  <contact bodies="torso"/>
</sweep>
