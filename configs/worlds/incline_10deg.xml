<?xml version="1.0"?>
<!-- An endless 10° incline rising along +x (the paper skates up a 10° incline). -->
<skate_world name="incline_10deg" format="1">
  <incline angle_deg="10" heading_deg="0" height="0" friction="0.8"/>
</skate_world>
