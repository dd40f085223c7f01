<?xml version="1.0"?>
<!-- Valid for the XML Schema, refused by the Schematron rules and by the loader: frame_position requires
     target (XSD 1.0 cannot make an attribute required for one value of type="..." only). -->
<stride version="1">
  <plugins><library name="stride_wholebody"/></plugins>
  <robot description="../../../../../robots/hrp2/hrp2.robot.xml"/>
  <hierarchy>
    <level name="goals">
      <term name="hand" type="frame_position" frame="r_hand"/>
    </level>
  </hierarchy>
</stride>
