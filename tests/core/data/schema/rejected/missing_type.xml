<?xml version="1.0"?>
<!-- rejected by the schema: a <term> without its required attribute type -->
<stride version="1">
  <plugins><library name="stride_wholebody"/></plugins>
  <robot description="../../../../../robots/hrp2/hrp2.robot.xml"/>
  <hierarchy>
    <level name="goals">
      <term name="hand" frame="r_hand" target="0.4 -0.3 0.9"/>
    </level>
  </hierarchy>
</stride>
