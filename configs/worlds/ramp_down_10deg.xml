<?xml version="1.0"?>
<!-- The paper's incline the other way: a platform 0.347 m high (the robot starts on it at the
     origin), a 2 m ramp down at 10° from x = 1.0 m to x = 2.970 m, then the flat floor. -->
<skate_world name="ramp_down_10deg" format="1">
  <ground height="0" friction="0.8"/>
  <ramp angle_deg="0" length="4" width="4" thickness="0.5" foot="-3 0" foot_height="0.347296"
        friction="0.8"/>
  <ramp angle_deg="10" length="2" width="4" thickness="0.3" foot="2.969616 0" heading_deg="180"
        friction="0.8"/>
</skate_world>
