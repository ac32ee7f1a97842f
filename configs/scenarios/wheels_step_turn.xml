<?xml version="1.0"?>
<!-- The paper's large-curvature turn on passive wheels (Sec. VI, Fig. 6), tight: standing, the
     robot steps its skates around (1.1 rad per cycle: the torso yaws with every skate pivoting
     on its contact, then each leg steps over the support triangle of the other three to half a
     cycle ahead of its nominal place) until its heading has changed by more than 90°, within
     1 m of torso path (seeds 1-5: 0.65-0.67 m; the turn of 0.3 rad a cycle took 3.5 m). EKF
     and seeded IMU noise. -->
<skate_scenario name="wheels_step_turn" format="1">
  <robot config="../robots/anymal_b_wheels.xml"/>
  <world file="../worlds/flat.xml"/>
  <run duration="28" seed="1"/>
  <commands>
    <at t="0" mode="stand"/>
    <at t="1.5" yaw_rate="0.3" mode="stand"/>
    <at t="26" mode="stand"/>
  </commands>
  <criteria>
    <criterion name="max_yaw_tracking_rms" value="0.1"/>
    <criterion name="min_step_turn_heading_change" value="1.5708"/>
    <criterion name="max_step_turn_path_length" value="1.0"/>
    <criterion name="max_height_deviation" value="0.08"/>
    <criterion name="max_roll_pitch" value="0.25"/>
    <criterion name="max_non_skate_contact_force" value="5"/>
    <criterion name="max_estimator_roll_pitch_rms" value="0.02"/>
    <criterion name="max_estimator_lateral_velocity_rms" value="0.05"/>
    <criterion name="max_estimator_vertical_velocity_rms" value="0.05"/>
    <criterion name="max_velocity_clamp_bound" value="0"/>
    <criterion name="max_ground_truth_readers" value="0"/>
  </criteria>
</skate_scenario>
