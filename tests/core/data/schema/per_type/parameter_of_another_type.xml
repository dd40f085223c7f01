<?xml version="1.0"?>
<!-- Valid for the XML Schema, refused by the Schematron rules and by the loader: reference is a parameter
     of other term types, not of frame_position. -->
<stride version="1">
  <plugins><library name="stride_wholebody"/></plugins>
  <robot description="../../../../../robots/hrp2/hrp2.robot.xml"/>
  <hierarchy>
    <level name="goals">
      <term name="hand" type="frame_position" frame="r_hand" target="0.4 -0.3 0.9" reference="0"/>
    </level>
  </hierarchy>
</stride>
