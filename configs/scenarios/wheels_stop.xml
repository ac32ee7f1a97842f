<?xml version="1.0"?>
<!-- Stopping on passive wheels: skating straight at 0.45 m/s commanded (0.59-0.60 m/s when the
     stop is asked, seeds 1-5), then asked to stop (mode stop: to standing, with no motion
     asked). The skating planner brakes on the hind toe claws
     (plugins/planners/skating/claw_brake.h): both hind skates glide back until their claws meet
     the ground, the claws' reference slows from the torso's speed to rest at 1 m/s², and they
     stay down, parked. Before the brake the robot coasted on its rolling resistance. EKF and
     seeded IMU noise. -->
<skate_scenario name="wheels_stop" format="1">
  <robot config="../robots/anymal_b_wheels.xml"/>
  <world file="../worlds/flat.xml"/>
  <run duration="13" seed="1"/>
  <commands>
    <at t="0" mode="stand"/>
    <at t="1" forward="0.45" mode="skate_forward"/>
    <at t="10" mode="stop"/>
  </commands>
  <criteria>
    <criterion name="min_stop_speed" value="0.5"/>
    <criterion name="max_stop_time" value="1.5"/>
    <criterion name="max_stop_distance" value="0.35"/>
    <criterion name="max_height_deviation" value="0.08"/>
    <criterion name="max_roll_pitch" value="0.25"/>
    <criterion name="max_non_skate_contact_force" value="5"/>
    <criterion name="max_claw_contact_outside_push" value="0.01"/>
    <criterion name="min_push_alternation" value="1"/>
    <criterion name="max_estimator_roll_pitch_rms" value="0.02"/>
    <criterion name="max_estimator_lateral_velocity_rms" value="0.05"/>
    <criterion name="max_estimator_vertical_velocity_rms" value="0.05"/>
    <criterion name="max_estimator_distance_error" value="0.02"/>
    <criterion name="max_velocity_clamp_bound" value="0"/>
    <criterion name="max_ground_truth_readers" value="0"/>
  </criteria>
</skate_scenario>
