<?xml version="1.0"?>
<!-- The walking hierarchy (hrp2_walking.xml) with landing regions as wide as HRP-2's legs reach, an
     extension of the paper's footstep box (docs/balance.md, "Wider landing regions"): steps up to 0.3 m
     forward and backward (paper: 0.2 m) and lateral distances up to 0.35 m (paper: 0.30 m). Every landing
     place of this box is reachable with both soles flat, the CoM at the preview's height and the torso
     upright once the CoM is 15 % of the way to the new foot (tests/python/test_reach.py). -->
<stride version="1">
  <include file="hrp2_walking.xml"/>
  <override name="preview" step_x_min="-0.3" step_x_max="0.3" step_lateral_max="0.35"/>
</stride>
