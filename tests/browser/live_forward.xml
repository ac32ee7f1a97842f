<?xml version="1.0"?>
<!-- The live view test's teleop script (live_test.sh): stand 1 s, skate forward at 0.35 m/s
     for 14 s, stand. -->
<skate_scenario name="live_forward" format="1">
  <robot config="../../configs/robots/anymal_b_wheels.xml"/>
  <world file="../../configs/worlds/flat.xml"/>
  <run duration="17" seed="1"/>
  <commands>
    <at t="0" mode="stand"/>
    <at t="1" forward="0.35" mode="skate_forward"/>
    <at t="15" forward="0" mode="stand"/>
  </commands>
</skate_scenario>
