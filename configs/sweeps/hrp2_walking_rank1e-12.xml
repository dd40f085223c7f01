<?xml version="1.0"?>
<!-- The walking hierarchy (../hrp2_walking.xml) with the solver's former QR rank threshold, 1e-12 (a remaining
     column norm of 1e-6; the default is 1e-14: docs/hqp-solver.md, "Rank decisions"). For the rank-threshold
     sweep (rank_threshold.xml). -->
<stride version="1">
  <include file="../hrp2_walking.xml"/>
  <solver max_iterations="200" rank_tolerance="1e-12"/>
</stride>
