<?xml version="1.0"?>
<!-- The second, heavier robot (ANYmal-C-like) on the same passive wheels. -->
<skate_robot name="anymal_c_wheels" format="1">
  <urdf file="anymal_c.urdf"/>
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
  <skate model="skate::WheelSkate">
    <param name="radius" value="0.04"/>
    <param name="rolling_resistance" value="0.015"/>
    <param name="mu_lateral" value="0.5"/>
    <param name="mu_push" value="0.6"/>
  </skate>
  <estimator class="skate::EkfEstimator">
    <!-- The wheels are 1 % worn: the estimator's nominal radius rolls 1 % further than they. -->
    <param name="wheel_radius_scale" value="1.01"/>
    <!-- The AHRS's yaw drift, as on anymal_b_wheels.xml. -->
    <param name="imu_yaw_noise" value="0.01"/>
    <!-- A push's claw holds only when the foot has pitched onto it and pushes along the glide:
         by force alone a claw that missed the ground was taken as planted (wheels_turn without
         encoders, seed 1: the estimate 0.79 m/s while the robot stood; glide RMS 0.22-0.33 ->
         0.06 m/s, and seed 5 no longer falls). -->
    <param name="claw_detection" value="force_and_geometry"/>
  </estimator>
  <planner class="skate::SkatingPlanner">
    <!-- Claws at the toes only: skating forward the hind toe claws brake; skating backward
         there is no heel claw to brake on, and the robot coasts to a stop. -->
    <param name="backward_brake" value="off"/>
    <!-- The heavier torso's COM sits slightly right of B: a wider lean keeps it toward the
         pushing leg at every push start. -->
    <param name="lean" value="0.045"/>
  </planner>
  <controller class="skate::VmcController"/>
</skate_robot>
