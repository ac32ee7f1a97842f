<?xml version="1.0"?>
<!-- A short teleop script (security tests): stand, skate forward for 6 s, stand. -->
<skate_scenario name="teleop_forward_short" format="1">
  <robot config="../../configs/robots/anymal_b_wheels.xml"/>
  <world file="../../configs/worlds/flat.xml"/>
  <run duration="9" seed="1"/>
  <commands>
    <at t="0" mode="stand"/>
    <at t="1" forward="0.35" mode="skate_forward"/>
    <at t="7" forward="0" mode="stand"/>
  </commands>
</skate_scenario>
