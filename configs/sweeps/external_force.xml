<?xml version="1.0"?>
<!-- A push that lasts, estimated while it acts (docs/balance.md, "A push that lasts"): the coarse map's
     moments and directions (push_map_coarse.xml) walking in place with the push-recovery hierarchy, with
     and without the estimated external force fed to the preview (`force`; `force_timing`: fed to the
     step-timing test too; `force_decay*`: the preview expects it to end sooner), for impulses and pulses
     of 0.1 and 0.3 s. Magnitudes up to 80 N·s: a 0.3 s pulse is survived above 40 along ±x. -->
<sweep name="external_force" version="1">
  <scenario file="../scenarios/walk_in_place.xml"/>
  <engines names="ideal ode"/>
  <directions count="8"/>
  <phases origin="2.15" cycle="1.6" count="8"/>
  <pulses durations="0.001 0.1 0.3"/>
  <magnitude low="0" high="80" resolution="2"/>
  <contact bodies="torso"/>
  <variants>
    <variant name="push_recovery" hierarchy="../hrp2_walking_push_recovery.xml"/>
    <variant name="force" hierarchy="../hrp2_walking_push_recovery_force.xml"/>
    <variant name="force_timing" hierarchy="../hrp2_walking_push_recovery_force.xml">
      <set object="preview" parameter="external_force_timing" value="true"/>
    </variant>
    <variant name="force_decay005" hierarchy="../hrp2_walking_push_recovery_force.xml">
      <set object="preview" parameter="external_force_decay" value="0.05"/>
    </variant>
    <variant name="force_decay002" hierarchy="../hrp2_walking_push_recovery_force.xml">
      <set object="preview" parameter="external_force_decay" value="0.02"/>
    </variant>
  </variants>
  <run after_push="4" settle_window="1.6"/>
</sweep>
