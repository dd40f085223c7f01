<?xml version="1.0"?>
<!-- The walking hierarchy (../hrp2_walking.xml) with a 1 ms wall-clock budget per solve: at the budget the
     solver stops, the cycle is Degraded (its point, when the critical levels hold) or falls back to the
     last command, and the next cycle continues from the working set reached (docs/hierarchy-xml.md,
     <failure>). For the time-budget sweep (time_budget.xml). -->
<stride version="1">
  <include file="../hrp2_walking.xml"/>
  <solver max_iterations="200" time_budget="0.001"/>
</stride>
