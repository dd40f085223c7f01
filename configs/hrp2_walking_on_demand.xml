<?xml version="1.0"?>
<!-- The walking hierarchy (hrp2_walking.xml) with steps on demand, an extension of the paper's walk that
     never stops (docs/balance.md, "Steps on demand"): the robot stands on both feet; when its capture point
     leaves the standing CoP box (standing has no recovery any more) it steps, the foot on that side first,
     lifting 0.1 s later; once a step of the walk has landed with the feet side by side and the capture
     point 3 cm inside the box, it stands again. -->
<stride version="1">
  <include file="hrp2_walking.xml"/>
  <override name="schedule" gait="on_demand" step_lead="0.1"/>
  <override name="preview" stand_margin="0.03" stand_stagger="0.05"/>
</stride>
