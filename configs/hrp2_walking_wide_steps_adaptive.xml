<?xml version="1.0"?>
<!-- Wider landing regions (hrp2_walking_wide_steps.xml) with step-timing adaptation
     (hrp2_walking_adaptive_timing.xml): docs/balance.md, "Wider landing regions". -->
<stride version="1">
  <include file="hrp2_walking_wide_steps.xml"/>
  <override name="preview" step_timing="adaptive" min_step_remaining="0.3" timing_resolution="0.1"/>
</stride>
