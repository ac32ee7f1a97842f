<?xml version="1.0"?>
<!-- The paper's small-curvature turn on passive wheels (Sec. VI, Fig. 6): yawing the torso
     while gliding, 0.1 rad/s at 0.3 m/s (radius 3 m). A skate cannot slide sideways and its yaw
     is the torso's, so the torso turns about the front skates' contacts (it crabs sideways) and
     each hind skate is set down ahead of the drift the turn gives it. The large curvature, by
     stepping, is wheels_step_turn. EKF and seeded IMU noise. -->
<skate_scenario name="wheels_turn" format="1">
  <robot config="../robots/anymal_b_wheels.xml"/>
  <world file="../worlds/flat.xml"/>
  <run duration="16" seed="1"/>
  <commands>
    <at t="0" mode="stand"/>
    <at t="1" forward="0.3" yaw_rate="0.1" mode="skate_forward"/>
    <at t="14" mode="stand"/>
  </commands>
  <criteria>
    <criterion name="max_yaw_tracking_rms" value="0.1"/>
    <criterion name="min_final_heading_change" value="1.0"/>
    <criterion name="max_height_deviation" value="0.08"/>
    <criterion name="max_roll_pitch" value="0.25"/>
    <criterion name="max_non_skate_contact_force" value="5"/>
    <criterion name="max_estimator_roll_pitch_rms" value="0.02"/>
    <criterion name="max_estimator_lateral_velocity_rms" value="0.05"/>
    <criterion name="max_estimator_vertical_velocity_rms" value="0.05"/>
    <criterion name="max_velocity_clamp_bound" value="0"/>
    <criterion name="max_ground_truth_readers" value="0"/>
    <criterion name="min_claw_bite_fraction" value="0.4"/>
    <!-- The estimator on passive wheels with encoders (issue: estimator glide). -->
    <!-- Without wheel encoders (taken off in skate run: leg odometry, the claws' bites and the
         IMU only): 1.25 x the worst of seeds 1-5 at most (worst 0.05882 m/s, 0.1199,
         0.1475). With the cheaper gait's longer glide nothing measures the glide for
         longer: with the earlier gait the worst were 0.0625, 0.0511, 0.0671
         (bounds 0.078, 0.063, 0.083). -->
    <criterion name="max_estimator_glide_velocity_rms" value="0.05"
               without_wheel_encoders="0.073"/>
    <criterion name="max_estimator_distance_error" value="0.02"
               without_wheel_encoders="0.149"/>
    <criterion name="max_host_cot_error" value="0.10"
               without_wheel_encoders="0.184"/>
  </criteria>
</skate_scenario>
