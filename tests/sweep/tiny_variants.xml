<?xml version="1.0"?>
<!-- tiny_bisect.xml's cells for two variants, the second one's limit 5 N·s higher in the fake stride-sim
     (`fake.margin`): the outputs' comparison of variants. -->
<sweep name="tiny_variants" version="1">
  <scenario file="../../configs/scenarios/walk_in_place.xml"/>
  <engines names="ideal"/>
  <directions degrees="0 90"/>
  <phases origin="1.25" cycle="1.6" count="2"/>
  <pulses durations="0.001"/>
  <magnitude low="0" high="40" resolution="5"/>
  <variants>
    <variant name="base"/>
    <variant name="wider"><set object="fake" parameter="margin" value="5"/></variant>
  </variants>
</sweep>
