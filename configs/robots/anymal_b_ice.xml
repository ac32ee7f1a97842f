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
    <!-- Down only once the claw is 0.2 mm below the blade's lowest point (the blade lifted, the
         whole leg's load on the claw), up again at 0.1 mm above it. With the default
         (down within 0.2 mm above) the first push from rest was taken as planted while the
         blade still carried 40 % of the leg's load (claw 52 N, blade 35 N): the claw slid at
         its friction, 0.8, leg odometry read the slide as the torso's speed, and the estimate
         left that push 0.20-0.22 m/s fast; nothing measures the glide until the next push, so
         the distance error was 3-7 % (ice_straight, seeds 1-5 and regress's trials). Now
         0.3-0.8 %. -->
    <param name="claw_contact_height" value="-0.0002"/>
    <param name="claw_release_height" value="0.0001"/>
    <param name="imu_yaw_noise" value="0.01"/>
  </estimator>
  <planner class="skate::SkatingPlanner">
    <!-- The blades' picks are at their toes: skating forward the hind picks brake; skating
         backward there is none to brake on, and the robot glides to a stop. -->
    <param name="backward_brake" value="off"/>
    <!-- A cheaper gait than the defaults (issue 22), from a random search with the claw
         detection above, judged on ice_straight (seeds 1-5 and regress's five trials),
         ice_turn (seeds 1-5, regress's trial conditions, and a claw threshold 0.1 mm lower),
         ice_straight_60s: a longer glide, a larger lean, a shorter swing. ice_straight's COT
         0.154-0.156 over seeds 1-10 (0.213 with the defaults); ice_turn's roll/pitch at most
         0.10 (seeds 1-10). The gait before it (glide 0.375 s, lean 0.0329 m, swing 0.0485 m,
         push 0.418 s, swing 0.305 s, kd_force z 600, kd_swing 8: COT 0.160) fell in ice_turn
         on seeds 2 and 4 (and 1) with each of four claw thresholds 0.2-0.5 mm below the
         default: it turned on a knife edge. The wheeled robot's gait, gliding 0.454 s, skates straight on
         blades at about 0.13 but falls in ice_turn on every seed. -->
    <param name="lean" value="0.0295"/>
    <param name="lean_crossing" value="0.276"/>
    <param name="swing_height" value="0.0313"/>
    <param name="push_duration" value="0.393"/>
    <param name="swing_duration" value="0.277"/>
    <param name="glide_duration" value="0.413"/>
  </planner>
  <controller class="skate::VmcController">
    <!-- More vertical, roll and pitch damping than the defaults, as on wheels: part of the
         same search. -->
    <param name="kd_force" value="150 150 450"/>
    <param name="kd_torque" value="80 100 30"/>
  </controller>
</skate_robot>
