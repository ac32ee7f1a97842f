<?xml version="1.0"?>
<!-- A small sweep for the shard and cluster tests: 3 frictions x 2 headings (a seeded random
     sample) x 1 seed = 6 jobs. -->
<skate_sweep name="small" format="1">
  <scenario file="short_skate.xml"/>
  <seeds count="1" base="7"/>
  <parameter name="friction_scale" from="0.6" to="1.4" step="0.4"/>
  <parameter name="initial_yaw" random="2" min="-10" max="10" seed="3"/>
  <map x="friction_scale" y="initial_yaw"/>
  <log level="none"/>
</skate_sweep>
