<?xml version="1.0"?>
<!-- The walking hierarchy with the extensions that raise its push limits over the whole coarse map
     (docs/balance.md, "The joint acceleration clip, with the extensions"): landing regions as wide as the
     legs reach (hrp2_walking_wide_steps.xml), step-timing adaptation, and eq. 9's joint accelerations
     clipped at 200 rad/s² instead of 100, so that the upper body can be braked after a push on the torso.
     The sweep's variant `wide_adaptive_clip200` (configs/sweeps/wide_steps.xml). -->
<stride version="1">
  <include file="hrp2_walking_wide_steps_adaptive.xml"/>
  <override name="joint_limits" max_acceleration="200"/>
</stride>
