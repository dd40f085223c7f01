<?xml version="1.0"?>
<!-- Steps on demand (hrp2_walking_on_demand.xml) with step-timing adaptation (as in
     hrp2_walking_adaptive_timing.xml): a step demanded by a push lands earlier when only an earlier
     touchdown has a recovery (docs/balance.md, "Steps on demand"). -->
<stride version="1">
  <include file="hrp2_walking_on_demand.xml"/>
  <override name="preview" step_timing="adaptive" min_step_remaining="0.3" timing_resolution="0.1"/>
</stride>
