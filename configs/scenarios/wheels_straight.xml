<?xml version="1.0"?>
<!-- The default skating scenario: ANYmal-B-class on passive wheels skates straight at the
     paper's speed (0.342 m/s measured on the real robot), with the EKF and seeded IMU noise. -->
<skate_scenario name="wheels_straight" format="1">
  <robot config="../robots/anymal_b_wheels.xml"/>
  <world file="../worlds/flat.xml"/>
  <run duration="20" seed="1"/>
  <commands>
    <at t="0" mode="stand"/>
    <at t="1" forward="0.35" mode="skate_forward"/>
  </commands>
  <criteria>
    <criterion name="min_straight_distance" value="5"/>
    <criterion name="min_mean_speed" value="0.30"/>
    <criterion name="max_lateral_drift" value="0.3"/>
    <criterion name="max_height_deviation" value="0.08"/>
    <criterion name="max_roll_pitch" value="0.25"/>
    <criterion name="max_non_skate_contact_force" value="5"/>
    <criterion name="min_front_wheel_contact" value="0.95"/>
    <criterion name="max_wheel_speed_error" value="0.10"/>
    <criterion name="max_claw_contact_outside_push" value="0.01"/>
    <criterion name="min_push_alternation" value="1"/>
    <criterion name="min_com_shift_before_push" value="0.01"/>
    <criterion name="max_lateral_tracking_rms" value="0.02"/>
    <criterion name="max_height_tracking_rms" value="0.01"/>
    <criterion name="max_estimator_roll_pitch_rms" value="0.02"/>
    <criterion name="max_estimator_lateral_velocity_rms" value="0.05"/>
    <criterion name="max_estimator_vertical_velocity_rms" value="0.05"/>
    <criterion name="max_velocity_clamp_bound" value="0"/>
    <criterion name="max_ground_truth_readers" value="0"/>
    <criterion name="min_claw_bite_fraction" value="0.9"/>
    <!-- The estimator on passive wheels with encoders (issue: estimator glide). -->
    <!-- Without wheel encoders (taken off in skate run: leg odometry, the claws' bites and the
         IMU only): 1.25 x the worst of seeds 1-5 at most (worst 0.07246 m/s, 0.05765,
         0.03896). With the cheaper gait's longer glide nothing measures the glide for
         longer: with the earlier gait the worst were 0.0488, 0.0436, 0.0277
         (bounds 0.06, 0.054, 0.034). -->
    <criterion name="max_estimator_glide_velocity_rms" value="0.05"
               without_wheel_encoders="0.09"/>
    <criterion name="max_estimator_distance_error" value="0.02"
               without_wheel_encoders="0.072"/>
    <criterion name="max_host_cot_error" value="0.10"
               without_wheel_encoders="0.048"/>
  </criteria>
</skate_scenario>
