<?xml version="1.0"?>
<!-- The push-recovery map of walking in place at the resolution an ODE study of about half an hour on two
     cores affords (docs/balance.md): 8 directions × 8 phases × 2 pulses, the largest impulse survived per
     cell by bisection between 0 and 40 N·s to 2 N·s, pushed on the torso. push_map.xml is the full map.

     Phases 0.2 s apart over one gait cycle of 1.6 s (walk_in_place: left lift-off at 2.0 s, touchdown at
     2.7 s, right lift-off at 2.8 s, touchdown at 3.5 s, next left lift-off at 3.6 s), so that both double
     supports are sampled:
       0-2   2.15 2.35 2.55 s  left foot in the air (0.15, 0.35, 0.55 s after its lift-off)
       3     2.75 s            double support after the left touchdown
       4-6   2.95 3.15 3.35 s  right foot in the air
       7     3.55 s            double support after the right touchdown -->
<sweep name="push_map_coarse" version="1">
  <scenario file="../scenarios/walk_in_place.xml"/>
  <engines names="ode"/>
  <directions count="8"/>
  <phases origin="2.15" cycle="1.6" count="8"/>
  <pulses durations="0.001 0.1"/>
  <magnitude low="0" high="40" resolution="2"/>
  <contact bodies="torso"/>
  <run after_push="4" settle_window="1.6"/>
</sweep>
