<?xml version="1.0"?>
<!-- The browser tests' wheels_incline_10deg (configs/scenarios/wheels_incline_10deg.xml), 9 s:
     from the platform onto the 10° ramp down. -->
<skate_scenario name="wheels_incline_10deg_short" format="1">
  <robot config="../../../configs/robots/anymal_b_wheels.xml"/>
  <world file="../../../configs/worlds/ramp_down_10deg.xml"/>
  <run duration="9" seed="1"/>
  <commands>
    <at t="0" mode="stand"/>
    <at t="1" forward="0.25" mode="skate_forward"/>
  </commands>
  <criteria>
    <criterion name="max_roll_pitch" value="0.25"/>
  </criteria>
</skate_scenario>
