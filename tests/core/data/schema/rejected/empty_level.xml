<?xml version="1.0"?>
<!-- rejected by the schema: a level without a term -->
<stride version="1">
  <plugins><library name="stride_wholebody"/></plugins>
  <robot description="../../../../../robots/hrp2/hrp2.robot.xml"/>
  <hierarchy>
    <level name="goals"/>
  </hierarchy>
</stride>
