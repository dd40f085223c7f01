<?xml version="1.0"?>
<!-- rejected by the schema: an element the format does not have (<levle>) -->
<stride version="1">
  <plugins><library name="stride_wholebody"/></plugins>
  <robot description="../../../../../robots/hrp2/hrp2.robot.xml"/>
  <hierarchy>
    <levle name="goals">
      <term name="hand" type="frame_position" frame="r_hand" target="0.4 -0.3 0.9"/>
    </levle>
  </hierarchy>
</stride>
