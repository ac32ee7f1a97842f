<?xml version="1.0"?>
<!-- Flat floor with a 10° ramp 3 m long starting at x = 2 m: the robot starts on the flat,
     climbs the ramp and (backwards) runs out onto the flat again. -->
<skate_world name="ramp_10deg" format="1">
  <ground height="0" friction="0.8"/>
  <ramp angle_deg="10" length="3" width="4" thickness="0.3" foot="2 0" heading_deg="0" friction="0.8"/>
</skate_world>
