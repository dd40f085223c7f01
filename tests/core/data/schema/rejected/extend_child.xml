<?xml version="1.0"?>
<!-- rejected by the schema: <extend> takes terms only -->
<stride version="1">
  <include file="../../../../../configs/hrp2_stand.xml"/>
  <extend level="objectives">
    <level name="more"/>
  </extend>
</stride>
