<?xml version="1.0"?>
<!-- A payload known to the controller's model against the same payload unknown to it: 0 and
     10 kg ahead of and above the torso's centre, declared (a <payload> in the job's robot
     config copy) or not (skate run's payload option), 2 seeds: 8 jobs. -->
<skate_sweep name="payload_declared" format="1">
  <scenario file="short_skate.xml"/>
  <seeds count="2" base="9"/>
  <parameter name="payload_mass" values="0 5"/>
  <parameter name="payload_declared" values="0 1"/>
  <parameter name="payload_x" values="0.05"/>
  <parameter name="payload_z" values="0.08"/>
  <map x="payload_mass" y="payload_declared"/>
  <log level="summary"/>
</skate_sweep>
