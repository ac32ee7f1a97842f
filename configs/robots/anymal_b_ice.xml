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
    <!-- A cheaper gait than the defaults (issue 22), from a random search judged on
         ice_straight and ice_turn, seeds 1-5: a longer glide, a larger lean, a higher swing.
         ice_straight's COT 0.160-0.161 (0.213 with the defaults). The wheeled robot's gait,
         gliding 0.454 s, skates straight on blades at about 0.13 but falls in ice_turn on every seed;
         this one turns 1.29-1.30 rad with roll/pitch up to 0.188 (0.099 with the defaults). -->
    <param name="lean" value="0.0329"/>
    <param name="lean_crossing" value="0.327"/>
    <param name="swing_height" value="0.0485"/>
    <param name="push_duration" value="0.418"/>
    <param name="swing_duration" value="0.305"/>
    <param name="glide_duration" value="0.375"/>
  </planner>
  <controller class="skate::VmcController">
    <!-- More vertical, roll and pitch damping and swing damping than the defaults, as on
         wheels: part of the same search. -->
    <param name="kd_force" value="150 150 600"/>
    <param name="kd_torque" value="80 100 30"/>
    <param name="kd_swing" value="8"/>
  </controller>
</skate_robot>
