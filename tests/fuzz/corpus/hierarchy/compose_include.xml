<?xml version="1.0"?>
<!-- Composition: levels and terms added to an included hierarchy, then overridden. -->
<stride version="1">
  <include file="part1.xml"/>
  <level name="first" before="goals"><term name="a" type="toy_target" variable="qdd" target="1 2 3"/></level>
  <level name="last" after="goals" weight="2"><term name="b" type="toy_target" variable="qdd" target="1 2 3"/></level>
  <extend level="goals"><term name="c" type="toy_target" variable="qdd" target="1 2 3"/></extend>
  <override name="c" target="3 2 1"/>
  <override level="last" weight="3"/>
</stride>
<!--next-file-->
<stride>
  <robot type="toy_robot" dofs="3"/>
  <hierarchy>
    <level name="goals"><term name="hand" type="toy_target" variable="qdd" target="0.1 0.2 0.3"/></level>
  </hierarchy>
</stride>
