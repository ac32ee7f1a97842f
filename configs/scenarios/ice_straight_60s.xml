<?xml version="1.0"?>
<!-- ice_straight for a minute: what the estimator loses on blades over a long glide, with no
     wheel encoders to measure it (leg odometry, the claws' bites, the IMU and its AHRS yaw). -->
<skate_scenario name="ice_straight_60s" format="1">
  <robot config="../robots/anymal_b_ice.xml"/>
  <world file="../worlds/flat.xml"/>
  <run duration="60" seed="1"/>
  <commands>
    <at t="0" mode="stand"/>
    <at t="1" forward="0.35" mode="skate_forward"/>
  </commands>
  <criteria>
    <criterion name="min_straight_distance" value="17"/>
    <criterion name="min_mean_speed" value="0.30"/>
    <criterion name="max_lateral_drift" value="0.3"/>
    <criterion name="max_height_deviation" value="0.08"/>
    <criterion name="max_roll_pitch" value="0.25"/>
    <criterion name="max_non_skate_contact_force" value="5"/>
    <criterion name="min_front_wheel_contact" value="0.95"/>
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
    <!-- The estimator over 60 s on blades, no encoder: 1.25 × the worst of seeds 1-5 at most
         (glide RMS 0.025-0.030 m/s, distance error 1.1-2.7 %, host COT error 1.1-2.8 %, yaw
         drift 0.002-0.016 rad at 60 s). -->
    <criterion name="max_estimator_glide_velocity_rms" value="0.037"/>
    <criterion name="max_estimator_distance_error" value="0.033"/>
    <criterion name="max_host_cot_error" value="0.034"/>
    <criterion name="max_estimator_yaw_drift" value="0.020"/>
  </criteria>
</skate_scenario>
