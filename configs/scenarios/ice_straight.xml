<?xml version="1.0"?>
<!-- ANYmal-B-class on ice blades skates straight, pushing off with the toe claws, at the
     paper's speed (0.342 m/s measured on the real robot), with the EKF and seeded IMU noise. -->
<skate_scenario name="ice_straight" format="1">
  <robot config="../robots/anymal_b_ice.xml"/>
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
    <!-- The estimator on ice, no wheel encoders (leg odometry, IMU, AHRS yaw): 1.25 × the
         worst of seeds 1-5 when set (glide RMS 0.044-0.051 m/s, distance error 3.0-4.4 %, host
         COT error 2.6-3.7 %). With the claw taken as down only once the blade has lifted
         (anymal_b_ice.xml) seeds 1-5 measure 0.017-0.022 m/s, 0.3-0.8 %, 0.3-1.4 %; the
         bounds are kept. As a Table I gait (skate regress) the trials give the simulated robot
         masses the host does not know (a 2.5 kg payload, links × 0.95): the host's COT, with
         its model's mass, is off by about as much (5.9 %, 7.4 %; on wheels 5.7 %, 5.9 %), so
         the host COT bound is the wheeled scenarios' 0.10, not 1.25 × the nominal runs'
         0.047. -->
    <criterion name="max_estimator_glide_velocity_rms" value="0.065"/>
    <criterion name="max_estimator_distance_error" value="0.055"/>
    <criterion name="max_host_cot_error" value="0.10"/>
  </criteria>
</skate_scenario>
