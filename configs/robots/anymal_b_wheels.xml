<?xml version="1.0"?>
<!-- ANYmal-B-class robot on passive wheels (the default robot). -->
<skate_robot name="anymal_b_wheels" format="1">
  <urdf file="anymal_b.urdf"/>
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
    <!-- Mirrored claws: a toe claw on the hind skates (they push skating forward), a heel claw
         on the front ones (skating backward); so neither end of a skate catches the ground
         where its slope changes (the ramp). -->
    <param name="heel_claw_position" value="-0.07 0 -0.02"/>
    <param name="claw_ends" value="mirrored"/>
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
    <!-- Tuned for a low cost of transport that passes every criterion of every wheeled
         scenario (skate regress's five Table I trials of wheels_straight: seeds, friction,
         initial yaw, link masses, payload): a random search over the gait's timing, lean and
         swing and the controller's gains. The longer glide is most of it, pushing less often
         (glide 0.2 s: COT 0.192 on seed 1; 0.35 s: 0.173; 0.5 s: 0.160, the rest as
         before). With the gains below, COT 0.130-0.134 over the five trials (0.191-0.220
         before; the legs' positive work on seed 1: glide 214 -> 121 J, push 191 -> 153 J,
         swing 46 -> 34 J). The lean keeps the COM shift before a push at 0.0146 m or more
         (bound 0.01): 0.0246 m was cheaper (0.128) but left 0.0123, and 0.0104 on a generated
         robot (skate robot init takes these from this file). The torso 1.5 cm ahead of the
         skates' centre. -->
    <param name="swing_height" value="0.0299"/>
    <param name="com_forward" value="0.015"/>
    <param name="lean" value="0.029"/>
    <param name="lean_crossing" value="0.383"/>
    <param name="push_duration" value="0.383"/>
    <param name="swing_duration" value="0.334"/>
    <param name="glide_duration" value="0.454"/>
    <!-- Backward skating pushes with the front legs: with realistic sensors and drives the
         forward gain left it at 0.29-0.30 m/s for 0.35 commanded (seeds 1-2); 0.6 reaches
         0.32 (the push then meets push_length_max). -->
    <param name="backward_speed_gain" value="0.6"/>
    <!-- The stepping turn (standing with a yaw rate): 1.1 rad per cycle of rotate + four
         shift-and-step pairs. Each step sets its skate down half a cycle ahead (turned
         +0.55 rad about the torso), so the rotation swings it through its nominal place to
         0.55 rad behind: 90° in one pass of steps, 0.65-0.67 m of torso path (the diagonal
         turn of 0.3 rad a cycle took 3.5 m; 0.6 rad a cycle, the most it can reach from
         nominal, 0.82-1.15 m). The torso shifts half the way to each support triangle's
         centroid, over 0.6 s (0.4 of the way left it within 1.0-1.4 cm of an edge). -->
    <param name="turn_step_angle" value="1.1"/>
    <param name="turn_step_lead" value="0.5"/>
    <param name="turn_shift_fraction" value="0.5"/>
    <param name="turn_rotate_duration" value="0.6"/>
    <param name="turn_shift_duration" value="0.6"/>
    <param name="turn_step_duration" value="0.6"/>
  </planner>
  <controller class="skate::VmcController">
    <!-- More vertical and roll/pitch damping than the defaults: the torso's bounce during the
         glide was half of the legs' positive work (COT 0.210 -> 0.186; with the gait above,
         vertical damping 600 rather than 450). A softer push spring (1200 N/m, default 1500)
         and more swing damping (8, default 4): part of the same search. -->
    <param name="kd_force" value="150 150 600"/>
    <param name="kd_torque" value="80 100 30"/>
    <param name="kp_push" value="1200"/>
    <param name="kd_swing" value="8"/>
  </controller>
</skate_robot>
