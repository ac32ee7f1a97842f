<?xml version="1.0"?>
<!-- The teleop tests' script (`skate teleop --script`, played on the wall clock against a
     robot in real time): stand, skate forward, turn left at 0.1 rad/s for 3 s while skating,
     straight again, stop. The skating planner keeps its balance through this turn; faster or
     longer turns (0.15-0.25 rad/s for 5 s) end in a fall in lockstep too. -->
<skate_scenario name="teleop_drive_turn_stop" format="1">
  <robot config="../../configs/robots/anymal_b_wheels.xml"/>
  <world file="../../configs/worlds/flat.xml"/>
  <run duration="17" seed="1"/>
  <commands>
    <at t="0" mode="stand"/>
    <at t="1" forward="0.35" mode="skate_forward"/>
    <at t="8" forward="0.35" yaw_rate="0.1" mode="skate_forward"/>
    <at t="11" forward="0.35" mode="skate_forward"/>
    <at t="14" mode="stop"/>
  </commands>
</skate_scenario>
