<?xml version="1.0"?>
<!-- A hierarchy of toy plugins whose solution is known in closed form (see test_controller.cpp). -->
<stride version="1">
  <plugins>
    <library name="stride_toy"/>
  </plugins>
  <robot name="robot" type="toy_robot" dofs="3" damping="2"/>
  <components>
    <component name="blocks" type="toy_blocks" block="y" size="2" max_size="4"/>
  </components>
  <hierarchy>
    <level name="limits">
      <term name="qdd_box" type="toy_box" variable="qdd" lower="-1" upper="1"/>
    </level>
    <level name="hard">
      <term name="sum" type="toy_sum" source="blocks" upper="0.5"/>
      <term name="couple" type="toy_coupling" a="qdd" b="y"/>
    </level>
    <level name="goals">
      <term name="qdd_goal" type="toy_target" variable="qdd" target="2 -0.3 0.4"/>
      <term name="y_goal" type="toy_target" variable="y" target="0.7 0.6 0.1 0.1" weight="0.5"/>
    </level>
  </hierarchy>
</stride>
