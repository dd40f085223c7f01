<?xml version="1.0"?>
<!-- rejected by the schema: an attribute that no term type declares (kpp) -->
<stride version="1">
  <plugins><library name="stride_wholebody"/></plugins>
  <robot description="../../../../../robots/hrp2/hrp2.robot.xml"/>
  <hierarchy>
    <level name="goals">
      <term name="hand" type="frame_position" frame="r_hand" target="0.4 -0.3 0.9" kpp="30"/>
    </level>
  </hierarchy>
</stride>
