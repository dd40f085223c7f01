<?xml version="1.0"?>
<!-- The push-recovery map of walking in place (docs/sweeps.md): 8 directions × 16 phases × 3 pulses, the
     largest impulse survived per cell by bisection between 0 and 40 N·s to 1 N·s, pushed on the torso.

     Phases: walk_in_place starts the step schedule at 0.2 s; with the schedule's 0.2 s standing start the
     left foot lifts off at 0.4 s, and every step lasts 0.8 s (0.7 s single support, then 0.1 s double
     support after the touchdown). The origin 2.05 s is 0.05 s after the left lift-off of the third step
     (two full cycles of walking before the first push), and 16 phases 0.1 s apart cover one cycle of 1.6 s:
       0-6   2.05 ... 2.65 s  left foot in the air, 0.05 s after lift-off ... 0.05 s before touchdown
       7     2.75 s           double support, 0.05 s after the left touchdown and before the right lift-off
       8-14  2.85 ... 3.45 s  right foot in the air
       15    3.55 s           double support after the right touchdown
     Each run lasts push time + pulse + 4 s + one settle window of 1.6 s (stride-sim's strict survival). -->
<sweep name="push_map" version="1">
  <scenario file="../scenarios/walk_in_place.xml"/>
  <engines names="ode"/>
  <directions count="8"/>
  <phases origin="2.05" cycle="1.6" count="16"/>
  <pulses durations="0.001 0.1 0.3"/>
  <magnitude low="0" high="40" resolution="1"/>
  <contact bodies="torso"/>
  <run after_push="4" settle_window="1.6"/>
</sweep>
