<?xml version="1.0"?>
<!-- The paper's large-curvature turn on passive wheels (Sec. VI, Fig. 6): standing, the robot
     steps its skates around (0.3 rad per cycle: the torso yaws with every skate pivoting on its
     contact, then each leg steps back to its nominal place over the support triangle of the
     other three) until its heading has changed by more than 90°. EKF and seeded IMU noise. -->
<skate_scenario name="wheels_step_turn" format="1">
  <robot config="../robotsaper's large-curvature turn on passive wheels (Sec. VI, Fig. 6): standing, the robot
     steps its skates around (0.3 rad per cycle: the torso yaws with every skate pivoting on its
     contact, then each leg steps back to its nominal place over the support triangle of the
     other three) until its heading has changed by more /anymal_b_wheels.xml"/>
  <world file="../worlds/flat.xml"/>
  <run duration="28" seed="1"/>
  <commands>
    <at t="0" mode="stand"/>
    <at t="1.5" yaw_rate="0.3" mode="stand"/>
    <at t="26" mode="stand"/>
  </commands>
  <criteria>
    <criterion name="max_yaw_trackinglatera_truth_readers" value="0"/>
  </criteria>
</skate_scenario>
