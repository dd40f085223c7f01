<?xml version="1.0"?>
<!-- The walking hierarchy (../hrp2_walking.xml) with a 1 ms budget per solve: at the budget the solver
     stops, the cycle is Degraded (its point, when the critical levels hold) or falls back to the last command, and the next cycle continues from the working set reached (docs/hierarchy-xml.md,
     <failure>). The budget runs on the solving thread's CPU clock, so that the map measures what the
     budget takes from the controller and not how busy the machine was (a real-time loop uses the wall clock,
     the default). For the time-budget sweep (time_budget.xml). -->
<stride version="1">
  <include file="../hrp2_walking.xml"/>
  <solver max_iterations="200" time_budget="0.001" budget_clock="thread"/>
</stride>
