<?xml version="1.0"?>
<!-- The paper's static walk (Table I: 0.057 m/s, COT 0.987 on the real robot): ANYmal-B-class on
     point feet, one leg at a time (LH LF RH RF), the torso shifted into the support triangle of
     the other three before each lift-off; EKF and seeded IMU noise. -->
<skate_scenario name="static_walk" format="1">
  <robot config="../robots/anymal_b_static_walk.xml"/>
  <world file="../worlds/flat.xml"/>
  <run duration="20" seed="1"/>
  <commands>
    <at t="0" mode="stand"/>
    <at t="1" forward="0.06" mode="walk"/>
  </commands>
  <criteria>
    <criterion name="min_mean_speed" value="0.05"/>
    <criterion name="max_speed_error" value="0.2"/>
    <criterion name="max_lateral_drift" value="0.3"/>
    <criterion name="min_com_support_margin" value="0.01"/>
    <criterion name="min_cot" value="0.5"/>
    <criterion name="max_cot" value="2.0"/>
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
