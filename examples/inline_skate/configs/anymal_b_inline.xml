<?xml version="1.0"?>
<!-- ANYmal-B-class robot on inline skates (examples/inline_skate): the built-in robot and
     controller stack, with the skate model from this project's plugin library.
     Relative paths resolve against this file: the build copies it next to anymal_b.urdf from
     the installed SDK (share/skate/configs/robots). The plugin is found through
     SKATE_PLUGIN_PATH (or add library="path/to/libinline_skate.so" to <skate>). -->
<skate_robot name="anymal_b_inline" format="1">
  <urdf file="anymal_b.urdf"/>
  <legs>
    <leg name="LF" foot_frame="LF_FOOT" nominal_joint_positions="0.03 0.4 -0.8"/>
    <leg name="RF" foot_frame="RF_FOOT" nominal_joint_positions="-0.03 0.4 -0.8"/>
    <leg name="LH" foot_frame="LH_FOOT" nominal_joint_positions="0.03 -0.4 0.8"/>
    <leg name="RH" foot_frame="RH_FOOT" nominal_joint_positions="-0.03 -0.4 0.8"/>
  </legs>
  <rates control_hz="400" physics_hz="1200"/>
  <dds domain="0" profile="loopback"/>
  <!-- A magnet and a Hall sensor on one wheel axle of each skate, as on the built-in wheel
       skate: without a measure of the glide the estimate drifted enough that this gait fell in
       three of seeds 1-5 (and passed seed 1 only by skating faster than it believed). -->
  <sensors>
    <wheel_encoders counts_per_revolution="16384"/>
  </sensors>
  <skate model="inline::InlineSkate">
    <param name="wheel_radius" value="0.03"/>
    <param name="wheelbase" value="0.07"/>
    <param name="axle_height" value="-0.01"/>
    <param name="rolling_resistance" value="0.015"/>
    <param name="mu_lateral" value="0.5"/>
    <param name="mu_push" value="0.6"/>
  </skate>
  <estimator class="skate::EkfEstimator">
    <!-- The AHRS's yaw drift fused, the torso 1.5 cm ahead and the damping of
         anymal_b_wheels.xml: with the defaults and the seeded sensors it fell at the 9th push. -->
    <param name="imu_yaw_noise" value="0.01"/>
  </estimator>
  <planner class="skate::SkatingPlanner">
    <param name="com_forward" value="0.015"/>
  </planner>
  <controller class="skate::VmcController">
    <param name="kd_force" value="150 150 450"/>
    <param name="kd_torque" value="80 100 30"/>
  </controller>
</skate_robot>
