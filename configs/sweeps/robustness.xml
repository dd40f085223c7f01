<?xml version="1.0"?>
<!-- The coarse push map (push_map_coarse.xml's axes) of the walking hierarchy on a simulated robot that is
     not its model (docs/sim.md, "Perturbations"; docs/balance.md, "Robustness"): every link's mass and
     inertia off by up to ±10 % with the command one control period late, and each of the two alone; the ground's friction coefficient
     0.5 instead of 0.9; noise on the state the controller reads. ODE only (the ideal engine integrates the
     controller's own model). -->
<sweep name="robustness" version="1">
  <scenario file="../scenarios/walk_in_place.xml"/>
  <engines names="ode"/>
  <directions count="8"/>
  <phases origin="2.15" cycle="1.6" count="8"/>
  <pulses durations="0.001 0.1"/>
  <magnitude low="0" high="40" resolution="2"/>
  <contact bodies="torso"/>
  <variants>
    <variant name="base"/>
    <variant name="mass10_latency1">
      <perturb key="mass" value="0.1"/><perturb key="latency" value="1"/><perturb key="seed" value="1"/>
    </variant>
    <variant name="mass10"><perturb key="mass" value="0.1"/><perturb key="seed" value="1"/></variant>
    <variant name="latency1"><perturb key="latency" value="1"/></variant>
    <!-- The same delays with the controller told of them (<latency periods="1">: it plans for the state one
         period ahead). -->
    <variant name="mass10_latency1_compensated" hierarchy="hrp2_walking_latency1.xml">
      <perturb key="mass" value="0.1"/><perturb key="latency" value="1"/><perturb key="seed" value="1"/>
    </variant>
    <variant name="latency1_compensated" hierarchy="hrp2_walking_latency1.xml">
      <perturb key="latency" value="1"/>
    </variant>
    <variant name="friction05"><perturb key="friction" value="0.5"/></variant>
    <variant name="sensing_noise">
      <perturb key="q_noise" value="0.001"/><perturb key="v_noise" value="0.01"/><perturb key="seed" value="1"/>
    </variant>
    <!-- The push-recovery set-up (wider landing regions, adaptive timing, the clip at 200 rad/s²) on the
         same robot: alone, and with the mass error and the delay it is told of. -->
    <variant name="push_recovery" hierarchy="../hrp2_walking_push_recovery.xml"/>
    <variant name="push_recovery_mass10_latency1_compensated" hierarchy="hrp2_walking_push_recovery_latency1.xml">
      <perturb key="mass" value="0.1"/><perturb key="latency" value="1"/><perturb key="seed" value="1"/>
    </variant>
  </variants>
  <run after_push="4" settle_window="1.6"/>
</sweep>
