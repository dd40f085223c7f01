<?xml version="1.0"?>
<!-- Every element and attribute of the format once (docs/hierarchy-xml.md), with an included part. -->
<stride version="1">
  <plugins path="plugins:../lib">
    <library name="stride_toy"/>
    <library file="lib/libextra.so"/>
  </plugins>
  <include file="part1.xml"/>
  <components>
    <component name="blocks" type="toy_blocks" library="stride_toy" block="y" size="2">
      <param name="max_size" value="4"/>
      <param name="urdf_file">robot.urdf</param>
    </component>
  </components>
  <hierarchy>
    <level name="limits" weight="2">
      <term name="box" type="toy_box" variable="qdd" lower="-1" upper="1" weight="0.5" active="false"/>
    </level>
    <level name="goals">
      <term type="toy_target" variable="qdd"><param name="target" value="2 -0.3 0.4"/></term>
    </level>
  </hierarchy>
  <solver max_iterations="50" time_budget="0.002" regularization="0 1e-6"/>
  <failure policy="safe" critical_levels="1" tolerance="1e-5"/>
  <latency periods="2"/>
  <level name="between" after="limits" weight="1.5">
    <term name="middle" type="toy_target" variable="qdd" target="0 0 0"/>
  </level>
  <extend level="goals"><term name="more" type="toy_target" variable="qdd" target="1 1 1"/></extend>
  <override level="goals" weight="3"/>
  <override name="box" weight="1" active="true" lower="-2"/>
  <override name="blocks" size="3"/>
</stride>
<!--next-file-->
<stride version="1">
  <robot name="robot" type="toy_robot" dofs="3" description="robot.robot.xml"/>
</stride>
