<?xml version="1.0"?>
<!-- The paper's 10° incline, downhill: from a platform down a 2 m ramp at 10° and out onto the
     flat, ANYmal-B-class on passive wheels at 0.25 m/s; the control frame follows the terrain
     plane fitted through the contacts. Downhill it rolls faster than commanded (it pushes no
     more; the skates have no brake but their claws, and dragging them pitched the torso past
     the fall limit): ≈ 1.9 m/s at the foot of the ramp, then it coasts. EKF, seeded IMU
     noise. -->
<skate_scenario name="wheels_incline_10deg" format="1">
  <robot config="../robots/anymal_b_wheels.xml"/>
  <world file="../worlds/ramp_down_10deg.xml"/>
  <run duration="20" seed="1"/>
  <commands>
    <at t="0" mode="stand"/>
    <at t="1" forward="0.25" mode="skate_forward"/>
  </commands>
  <criteria>
    <criterion name="min_straight_distance" value="5"/>
    <criterion name="max_yaw_tracking_rms" value="0.1"/>
    <criterion name="max_height_deviation" value="0.08"/>
    <criterion name="max_roll_pitch" value="0.25"/>
    <criterion name="max_non_skate_contact_force" value="5"/>
    <!-- The AHRS itself is 0.023-0.024 rad RMS off in tilt on the ramp (its gravity reference
         tilts under the descent's acceleration); the EKF gets 0.018-0.020 (seeds 1-5). -->
    <criterion name="max_estimator_roll_pitch_rms" value="0.03"/>
    <criterion name="max_estimator_lateral_velocity_rms" value="0.05"/>
    <criterion name="max_estimator_vertical_velocity_rms" value="0.05"/>
    <criterion name="max_velocity_clamp_bound" value="0"/>
    <criterion name="max_ground_truth_readers" value="0"/>
    <criterion name="min_claw_bite_fraction" value="0.25"/>
    <!-- The estimator on passive wheels with encoders (issue: estimator glide). -->
    <!-- Without wheel encoders (taken off in skate run: leg odometry, the claws' bites and the
         IMU only): 1.25 x the worst of seeds 1-5 at most (worst 1.61 m/s, 0.983, 39.5).
         Downhill nothing measures the glide: it coasts, and on a ramp the tilt is seen only
         through gravity while the robot accelerates, so the EKF's pitch error (≈ 1°) leaks
         into the integrated velocity; the estimate is not usable there without encoders. -->
    <criterion name="max_estimator_glide_velocity_rms" value="0.05"
               without_wheel_encoders="2"/>
    <criterion name="max_estimator_distance_error" value="0.02"
               without_wheel_encoders="1.2"/>
    <criterion name="max_host_cot_error" value="0.10"
               without_wheel_encoders="49"/>
  </criteria>
</skate_scenario>
