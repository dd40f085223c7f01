<?xml version="1.0"?>
<!-- rejected by the schema: <extend> needs level="..." -->
<stride version="1">
  <include file="../../../../../configs/hrp2_stand.xml"/>
  <extend>
    <term name="hand" type="frame_position" frame="r_hand" target="0.4 -0.3 0.9"/>
  </extend>
</stride>
