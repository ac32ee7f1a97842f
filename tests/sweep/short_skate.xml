<?xml version="1.0"?>
<!-- A short skating run for the sweep tests (not a shipped scenario): stand for 1 s, then skate
     straight; the metrics window starts at 2 s (evaluation::RunInfo::window_start). -->
<skate_scenario name="short_skate" format="1">
  <robot config="../../configs/robots/anymal_b_wheels.xml"/>
  <world file="../../configs/worlds/flat.xml"/>
  <run duration="4" seed="1"/>
  <commands>
    <at t="0" mode="stand"/>
    <at t="1" forward="0.35" mode="skate_forward"/>
  </commands>
  <criteria>
    <criterion name="min_mean_speed" value="0.15"/>
    <criterion name="max_roll_pitch" value="0.25"/>
    <criterion name="max_height_deviation" value="0.08"/>
    <criterion name="max_non_skate_contact_force" value="5"/>
  </criteria>
</skate_scenario>
