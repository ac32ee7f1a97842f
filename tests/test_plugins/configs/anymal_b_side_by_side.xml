<?xml version="1.0"?>
<!-- The shipped anymal_b_wheels.xml with a test skate: two wheels side by side. -->
<skate_robot name="anymal_b_side_by_side" format="1">
  <urdf file="../../../configs/robots/anymal_b.urdf"/>
  <legs>
    <leg name="LF" foot_frame="LF_FOOT" nominal_joint_positions="0.03 0.4 -0.8"/>
    <leg name="RF" foot_frame="RF_FOOT" nominal_joint_positions="-0.03 0.4 -0.8"/>
    <leg name="LH" foot_frame="LH_FOOT" nominal_joint_positions="0.03 -0.4 0.8"/>
    <leg name="RH" foot_frame="RH_FOOT" nominal_joint_positions="-0.03 -0.4 0.8"/>
  </legs>
  <rates control_hz="400" physics_hz="1200"/>
  <dds domain="0" profile="loopback"/>
  <!-- Encoders on the passive axles (docs/sensors.md); every other sensor and the drives take
       the ANYmal-class defaults. -->
  <sensors>
    <wheel_encoders counts_per_revolution="16384"/>
  </sensors>
  <!-- Two coaxial wheels side by side under each foot (tests/test_plugins/side_by_side_skate.cc),
       found through SKATE_PLUGIN_PATH (the build's test_plugins folder). -->
  <skate model="test::SideBySideSkate">
    <param name="radius" value="0.04"/>
    <param name="track" value="0.05"/>
  </skate>
  <estimator class="skate::EkfEstimator">
    <!-- The wheels are 1 % worn: the estimator's nominal radius rolls 1 % further than they. -->
    <param name="wheel_radius_scale" value="1.01"/>
    <!-- Fuse the AHRS's yaw (its drift, 30 °/h class, not its offset): from the gyro alone the
         heading was pulled 0.04 rad off by the wheels' slip where the ramp meets the flat, and
         at 2 m/s that is 0.05 m/s of lateral velocity error (wheels_incline_10deg, seeds 2-3:
         lateral velocity RMS 0.051-0.052 -> 0.009-0.015). -->
    <param name="imu_yaw_noise" value="0.01"/>
    <!-- A push's claw holds only when the foot has pitched onto it and pushes along the glide:
         by force alone a claw that missed the ground was taken as planted (wheels_turn without
         encoders, seed 1: the estimate 0.79 m/s while the robot stood; glide RMS 0.22-0.33 ->
         0.06 m/s, and seed 5 no longer falls). -->
    <param name="claw_detection" value="force_and_geometry"/>
  </estimator>
  <planner class="skate::SkatingPlanner">
    <!-- As `skate robot init` writes it for a skate the template was not tuned for: each push
         starts where this skate's claw meets the ground, each swing lifts from where the skate
         is (wheels_straight: 4.72 m at 0.259 m/s from the nominal push start; 6.95 m at 0.382). -->
    <param name="push_start" value="claw"/>
    <param name="swing_start_height" value="measured"/>
    <!-- Tuned for the lowest cost of transport that still passes every criterion on seeds 1-5
         with friction ±10 %: a lower swing, the torso 1.5 cm ahead of the skates' centre. -->
    <param name="swing_height" value="0.04"/>
    <param name="com_forward" value="0.015"/>
    <!-- Backward skating pushes with the front legs: with realistic sensors and drives the
         forward gain left it at 0.29-0.30 m/s for 0.35 commanded (seeds 1-2); 0.6 reaches
         0.32 (the push then meets push_length_max). -->
    <param name="backward_speed_gain" value="0.6"/>
    <!-- The stepping turn (standing with a yaw rate): 0.3 rad per cycle of rotate + four
         shift-and-step pairs, ≈ 3.8 s. -->
    <param name="turn_step_angle" value="0.3"/>
    <param name="turn_rotate_duration" value="0.6"/>
    <param name="turn_shift_duration" value="0.35"/>
    <param name="turn_step_duration" value="0.35"/>
  </planner>
  <controller class="skate::VmcController">
    <!-- More vertical and roll/pitch damping than the defaults: the torso's bounce during the
         glide was half of the legs' positive work (COT 0.210 -> 0.186). -->
    <param name="kd_force" value="150 150 450"/>
    <param name="kd_torque" value="80 100 30"/>
  </controller>
</skate_robot>
