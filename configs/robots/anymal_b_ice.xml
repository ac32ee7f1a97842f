<?xml version="1.0"?>
<!-- ANYmal-B-class robot on ice blades. -->
<skate_robot name="anymal_b_ice" format="1">
  <urdf file="anymal_b.urdf"/>
  <legs>
    <leg name="LF" foot_frame="LF_FOOT" nominal_joint_positions="0.03 0.4 -0.8"/>
    <leg name="RF" foot_frame="RF_FOOT" nominal_joint_positions="-0.03 0.4 -0.8"/>
    <leg name="LH" foot_frame="LH_FOOT" nominal_joint_positions="0.03 -0.4 0.8"/>
    <leg name="RH" foot_frame="RH_FOOT" nominal_joint_positions="-0.03 -0.4 0.8"/>
  </legs>
  <rates control_hz="400" physics_hz="1200"/>
  <dds domain="0" profile="loopback"/>
  <skate model="skate::IceBladeSkate">
    <param name="radius" value="0.12"/>
    <param name="friction_along" value="0.01"/>
    <param name="friction_across" value="0.3"/>
    <param name="mu_lateral" value="0.25"/>
  </skate>
  <estimator class="skate::EkfEstimator">
    <!-- A blade glides under any along-glide push force: the claw is known to be down from
         the foot's pitch onto its toe, not from the estimated force. -->
    <param name="claw_detection" value="geometry"/>
    <param name="imu_yaw_noise" value="0.01"/>
  </estimator>
  <planner class="skate::SkatingPlanner">
    <!-- The blades' picks are at their toes: skating forward the hind picks brake; skating
         backward there is none to brake on, and the robot glides to a stop. -->
    <param name="backward_brake" value="off"/>
  </planner>
  <controller class="skate::VmcController"/>
</skate_robot>
