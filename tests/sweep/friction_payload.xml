<?xml version="1.0"?>
<!-- The sweep of issue 19's done-when: friction (5 values) x payload (3) x 2 seeds of a short
     skating scenario, mapped over friction and payload. -->
<skate_sweep name="friction_payload" format="1">
  <scenario file="short_skate.xml"/>
  <seeds count="2" base="1"/>
  <parameter name="friction_scale" values="0.4 0.7 1.0 1.3 1.6"/>
  <parameter name="payload_mass" from="0" to="10" step="5"/>
  <parameter name="payload_x" values="0.05"/>
  <parameter name="payload_z" values="0.08"/>
  <map x="friction_scale" y="payload_mass"/>
  <log level="summary"/>
</skate_sweep>
