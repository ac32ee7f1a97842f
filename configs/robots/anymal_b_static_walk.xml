<?xml version="1.0"?>
<!-- ANYmal-B-class robot on its plain point feet, walking: static_walk (the paper's comparison gaits). -->
<skate_robot name="anymal_b_static_walk" format="1">
  <urdf file="anymal_b.urdf"/>
  <legs>
    <leg name="LF" foot_frame="LF_FOOT" nominal_joint_positions="0.03 0.4 -0.8"/>
    <leg name="RF" foot_frame="RF_FOOT" nominal_joint_positions="-0.03 0.4 -0.8"/>
    <leg name="LH" foot_frame="LH_FOOT" nominal_joint_positions="0.03 -0.4 0.8"/>
    <leg name="RH" foot_frame="RH_FOOT" nominal_joint_positions="-0.03 -0.4 0.8"/>
  </legs>
  <rates control_hz="400" physics_hz="1200"/>
  <dds domain="0" profile="loopback"/>
  <skate model="skate::PointFoot">
    <param name="radius" value="0.031"/>
    <param name="mu" value="0.6"/>
  </skate>
  <estimator class="skate::EkfEstimator"/>
  <planner class="skate::WalkingPlanner">
    <param name="gait" value="static_walk"/>
    <!-- The COM 5 cm inside the triangle of the three standing feet before a foot lifts: with
         3 cm the tracking error left it on the diagonal (the fourth foot unloaded). -->
    <param name="support_margin" value="0.05"/>
  </planner>
  <controller class="skate::VmcController">
    <!-- Point feet take forces along x too: the torso's x is tracked like y and z. -->
    <param name="wrench_weight_force" value="1 1 1"/>
    <param name="kp_force" value="800 800 1500"/>
    <param name="kd_force" value="200 150 150"/>
    <!-- With two (trot) or three (walk) point contacts, more attitude damping, less stiffness. -->
    <param name="kp_torque" value="300 400 200"/>
    <param name="kd_torque" value="60 80 40"/>
  </controller>
</skate_robot>
