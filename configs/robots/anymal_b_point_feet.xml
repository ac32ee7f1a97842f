<?xml version="1.0"?>
<!-- ANYmal-B-class robot on its plain point feet (walking). -->
<skate_robot name="anymal_b_point_feet" format="1">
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
  <estimator class="skate::GroundTruthEstimator"/>
  <planner class="skate::StandPlanner"/>
  <controller class="skate::JointPdController">
    <param name="kp" value="200"/>
    <param name="kd" value="5"/>
  </controller>
</skate_robot>
