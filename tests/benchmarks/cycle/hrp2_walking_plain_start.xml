<?xml version="1.0"?>
<!-- The walking hierarchy with the plain warm start: each cycle walks straight from the last solution to the
     optimum of the last working set (docs/hqp-solver.md, "Parametric warm start"). -->
<stride version="1">
  <include file="../../../configs/hrp2_walking.xml"/>
  <solver max_iterations="200" warm_start="plain"/>
</stride>
