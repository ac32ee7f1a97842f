<?xml version="1.0"?>
<!-- The browser tests' wheels_straight (configs/scenarios/wheels_straight.xml), 9 s: long
     enough for the replay test's t = 2 s -> 8 s, short enough to run in a few seconds. -->
<skate_scenario name="wheels_straight_short" format="1">
  <robot config="../../../configs/robots/anymal_b_wheels.xml"/>
  <world file="../../../configs/worlds/flat.xml"/>
  <run duration="9" seed="1"/>
  <commands>
    <at t="0" mode="stand"/>
    <at t="1" forward="0.35" mode="skate_forward"/>
  </commands>
  <criteria>
    <criterion name="max_roll_pitch" value="0.25"/>
  </criteria>
</skate_scenario>
