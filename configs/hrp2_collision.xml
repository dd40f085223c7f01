<?xml version="1.0"?>
<!--
  HRP-2 collision model for the collision_avoidance terms (plugins/collision, docs/collision.md): one shape
  per link, in the link frame, each containing the URDF collision geometry of that link (so that a
  distance kept in the model is a lower bound of the distance between the simulated geometries):
    arms: upper arm (LINK2) and forearm (LINK3) capsules around the URDF cylinders (radius + 5 mm), the
          wrist ball (LINK4), wrist box (LINK5) and gripper box (LINK6) in capsules, the shoulder ball (LINK0);
    legs: thigh (LINK2) and shank (LINK3) capsules around the URDF cylinders (radius + 5 mm); feet boxes;
    trunk: the URDF boxes of the waist (BODY) and of the chest (CHEST_LINK1).
  Obstacles are set by the scenario (<obstacles>, docs/sim.md) through the parameter collision.obstacles.
-->
<stride version="1">
  <plugins>
    <library name="stride_collision"/>
  </plugins>
  <components>
    <component name="collision" type="collision_model" robot="robot" max_obstacles="4">
      <param name="shapes">
        BODY        box      -0.01 0 0.1   0 0 0   0.2 0.25 0.11
        CHEST_LINK1 box      -0.03 0 0.13  0 0 0   0.3 0.35 0.26
        RARM_LINK0  sphere    0 0 0  0.05
        RARM_LINK2  capsule   0 0 -0.07   0 0 -0.22   0.045
        RARM_LINK3  capsule   0 0 -0.04   0 0 -0.21   0.04
        RARM_LINK4  sphere    0 0 0  0.035
        RARM_LINK5  capsule  -0.005 0 -0.05   -0.005 0 -0.09   0.055
        RARM_LINK6  capsule   0.035 0 -0.07   0.035 0 -0.13   0.04
        RLEG_LINK2  capsule   0 0 -0.05   0 0 -0.25   0.055
        RLEG_LINK3  capsule   0 0 -0.05   0 0 -0.25   0.055
        LLEG_LINK2  capsule   0 0 -0.05   0 0 -0.25   0.055
        LLEG_LINK3  capsule   0 0 -0.05   0 0 -0.25   0.055
        RLEG_LINK5  box       0.015 -0.0095 -0.0775   0 0 0   0.23 0.131 0.045
        LLEG_LINK5  box       0.015  0.0095 -0.0775   0 0 0   0.23 0.131 0.045
      </param>
    </component>
  </components>
</stride>
