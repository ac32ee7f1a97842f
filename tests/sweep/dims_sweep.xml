<?xml version="1.0"?>
<!-- The sweep parameters that edit the job's scenario, world or robot config: commanded speed
     and yaw rate, terrain incline, a plugin <param> by path. 2 x 2 x 2 x 2 = 16 jobs; full logs,
     so that the test reads what each job ran. -->
<skate_sweep name="dims" format="1">
  <scenario file="short_skate.xml"/>
  <seeds count="1" base="5"/>
  <parameter name="speed" values="0.2 0.35"/>
  <parameter name="yaw_rate" values="0 0.2"/>
  <parameter name="planner/swing_height" values="0.03 0.07"/>
  <parameter name="incline" values="0 3"/>
  <map x="speed" y="incline"/>
  <log level="full"/>
</skate_sweep>
