<?xml version="1.0"?>
<!-- The resume tests' sweep: tiny.xml's cells with a bisection between 0 and 40 N·s to 5 N·s (4 runs per
     cell when high falls, run one after the other), ideal engine. -->
<sweep name="tiny_bisect" version="1">
  <scenario file="../../configs/scenarios/walk_in_place.xml"/>
  <engines names="ideal"/>
  <directions degrees="0 90"/>
  <phases origin="1.25" cycle="1.6" count="2"/>
  <pulses durations="0.001"/>
  <magnitude low="0" high="40" resolution="5"/>
</sweep>
