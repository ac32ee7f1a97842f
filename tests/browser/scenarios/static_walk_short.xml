<?xml version="1.0"?>
<!-- The browser tests' static_walk (configs/scenarios/static_walk.xml), 9 s, on point feet. -->
<skate_scenario name="static_walk_short" format="1">
  <robot config="../../../configs/robots/anymal_b_static_walk.xml"/>
  <world file="../../../configs/worlds/flat.xml"/>
  <run duration="9" seed="1"/>
  <commands>
    <at t="0" mode="stand"/>
    <at t="1" forward="0.06" mode="walk"/>
  </commands>
  <criteria>
    <criterion name="max_roll_pitch" value="0.25"/>
  </criteria>
</skate_scenario>
