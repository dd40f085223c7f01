<?xml version="1.0"?>
<!-- The walking hierarchy (hrp2_walking.xml) with step-timing adaptation, an extension of the paper's fixed
     timing (docs/balance.md, "Step-timing adaptation"): in single support, when the walking model has no
     recovery with the nominal touchdown, the current step lands earlier — by the smallest multiple of
     0.1 s (the preview's sampling period) that has one, never less than 0.3 s before touchdown. -->
<stride version="1">
  <include file="hrp2_walking.xml"/>
  <override name="preview" step_timing="adaptive" min_step_remaining="0.3" timing_resolution="0.1"/>
</stride>
