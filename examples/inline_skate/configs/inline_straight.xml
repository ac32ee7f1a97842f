<?xml version="1.0"?>
<!-- The inline skate example's scenario: configs/scenarios/wheels_straight.xml's commands with
     the robot on inline skates. Its criteria say "it skates and does not fall": it travels,
     pushes with alternating claws only during pushes, and never falls. It does not yet meet the
     built-in wheel's lateral-tracking (2 cm) and lean-before-push (1 cm) criteria: the gait
     is tuned for a single wheel, and the two-wheel contact point moves between the wheels as the
     foot pitches. The wheel-speed criterion is left out (it was written when the simulator
     logged a leg's last wheel; it now logs the loaded one, not yet measured with this skate).
     flat.xml is copied from the installed SDK. -->
<skate_scenario name="inline_straight" format="1">
  <robot config="anymal_b_inline.xml"/>
  <world file="flat.xml"/>
  <run duration="20" seed="1"/>
  <commands>
    <at t="0" mode="stand"/>
    <at t="1" forward="0.35" mode="skate_forward"/>
  </commands>
  <criteria>
    <!-- The example's bounds, not the paper's: its two-wheel skate, with the built-in gait tuned
         for a single wheel, skates slowly (seeds 1-5 with the seeded sensors and its wheel
         encoders: net 0.090-0.102 m/s, 1.70-1.93 m, COT 0.83-0.97; bounds ≈ 0.8 × the worst).
         It shows a third-party skate loading, not a tuned gait. -->
    <criterion name="min_straight_distance" value="1.4"/>
    <criterion name="min_mean_speed" value="0.075"/>
    <criterion name="max_lateral_drift" value="0.3"/>
    <criterion name="max_height_deviation" value="0.08"/>
    <criterion name="max_roll_pitch" value="0.25"/>
    <criterion name="max_non_skate_contact_force" value="5"/>
    <criterion name="min_front_wheel_contact" value="0.95"/>
    <criterion name="max_claw_contact_outside_push" value="0.01"/>
    <criterion name="min_push_alternation" value="1"/>
    <criterion name="max_height_tracking_rms" value="0.01"/>
    <criterion name="max_estimator_roll_pitch_rms" value="0.02"/>
    <criterion name="max_estimator_lateral_velocity_rms" value="0.05"/>
    <criterion name="max_estimator_vertical_velocity_rms" value="0.05"/>
    <criterion name="max_velocity_clamp_bound" value="0"/>
    <criterion name="max_ground_truth_readers" value="0"/>
    <!-- The estimator with the encoders (seeds 1-5: glide RMS 0.006-0.008 m/s, distance error
         1.3-2.2 %, host COT error 1.3-2.0 %). -->
    <criterion name="max_estimator_glide_velocity_rms" value="0.05"/>
    <criterion name="max_estimator_distance_error" value="0.03"/>
    <criterion name="max_host_cot_error" value="0.10"/>
  </criteria>
</skate_scenario>
