<?xml version="1.0"?>
<!--
  HRP-2 walking with a right-hand target (hrp2_walking.xml), looking at the point the hand reaches for: the
  walking hierarchy is included whole and one level is added to it, `gaze` between the orientations and the
  objectives (as in hrp2_gaze.xml: above the posture, below everything that keeps the robot walking). The
  camera frame `gaze` (x = optical axis) is turned toward the hand's target. An example of composition
  (docs/hierarchy-xml.md, "Adding levels and terms to an included hierarchy").
-->
<stride version="1">
  <include file="hrp2_walking.xml"/>
  <plugins>
    <library name="stride_gaze"/>
  </plugins>

  <level name="gaze" before="objectives">
    <term name="gaze" type="gaze" frame="gaze" axis="1 0 0" target="0.45 -0.25 0.85" kp="25" kd="10" max_velocity="1.5"/>
  </level>
</stride>
