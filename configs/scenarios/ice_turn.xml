<?xml version="1.0"?>
<!-- A gliding turn on ice blades: yawing the torso while gliding, 0.1 rad/s at 0.3 m/s, as
     wheels_turn on wheels. A blade cannot slide sideways either: the torso turns about the
     front blades' contacts and each hind blade is set down ahead of the drift the turn gives
     it; the toe claws push. EKF and seeded IMU noise. -->
<skate_scenario name="ice_turn" format="1">
  <robot config="../robots/anymal_b_ice.xml"/>
  <world file="../worlds/flat.xml"/>
  <run duration="16" seed="1"/>
  <commands>
    <at t="0" mode="stand"/>
    <at t="1" forward="0.3" yaw_rate="0.1" mode="skate_forward"/>
    <at t="14" mode="stand"/>
  </commands>
  <criteria>
    <criterion name="max_yaw_tracking_rms" value="0.1"/>
    <criterion name="min_final_heading_change" value="0.7854"/>
    <criterion name="max_height_deviation" value="0.08"/>
    <criterion name="max_roll_pitch" value="0.25"/>
    <criterion name="max_non_skate_contact_force" value="5"/>
    <criterion name="max_estimator_roll_pitch_rms" value="0.02"/>
    <criterion name="max_estimator_lateral_velocity_rms" value="0.05"/>
    <criterion name="max_estimator_vertical_velocity_rms" value="0.05"/>
    <criterion name="max_velocity_clamp_bound" value="0"/>
    <criterion name="max_ground_truth_readers" value="0"/>
    <criterion name="min_claw_bite_fraction" value="0.4"/>
  </criteria>
</skate_scenario>
