<?xml version="1.0"?>
<!-- Two set-ups of the walking hierarchy on the coarse push map (push_map_coarse.xml's axes, docs/balance.md):
     `base`, the hierarchy as it is (configs/hrp2_walking.xml clips eq. 9's joint accelerations at
     100 rad/s², the snapshot's 50 doubled); `torque_only`, without the clip (the term's own default): the accelerations are bounded by the
     joint position limits' braking (eq. 9) and, through the dynamics, by the joint torque limits. -->
<sweep name="acceleration_limit" version="1">
  <scenario file="../scenarios/walk_in_place.xml"/>
  <engines names="ode"/>
  <directions count="8"/>
  <phases origin="2.15" cycle="1.6" count="8"/>
  <pulses durations="0.001 0.1"/>
  <magnitude low="0" high="40" resolution="2"/>
  <contact bodies="torso"/>
  <variants>
    <variant name="base"/>
    <variant name="torque_only"><set object="joint_limits" parameter="max_acceleration" value="inf"/></variant>
  </variants>
  <run after_push="4" settle_window="1.6"/>
</sweep>
