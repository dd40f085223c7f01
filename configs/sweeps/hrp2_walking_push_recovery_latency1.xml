<?xml version="1.0"?>
<!-- The push-recovery hierarchy (../hrp2_walking_push_recovery.xml) told that its commands act one control
     period late (<latency periods="1">, as hrp2_walking_latency1.xml does for the walking hierarchy). For the
     robustness sweep's set-ups of the extensions (robustness.xml). -->
<stride version="1">
  <include file="../hrp2_walking_push_recovery.xml"/>
  <latency periods="1"/>
</stride>
