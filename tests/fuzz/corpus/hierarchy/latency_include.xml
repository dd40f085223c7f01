<?xml version="1.0"?>
<!-- The walking hierarchy (../hrp2_walking.xml) told that its commands act one control period late: it plans
     each command for the state predicted one period ahead (docs/hierarchy-xml.md, <latency>). For the
     robustness sweep's delayed-command set-ups (robustness.xml). -->
<stride version="1">
  <include file="../hrp2_walking.xml"/>
  <latency periods="1"/>
</stride>
