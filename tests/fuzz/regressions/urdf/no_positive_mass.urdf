<?xml version="1.0"?>
<!--
  Skate: ANYmal-B-class quadruped ("anymal_b").
  Written for Skate from published numbers (ANYbotics' public ANYmal B simple description and
  specifications, MuJoCo Menagerie's ANYmal B model, Bjelonic et al., IROS 2018); it is not a copy
  of any upstream file. Primitives only, no meshes. See docs/robot.md.

  Units: m, kg, rad, N*m, rad/s. Base frame: x forward, y left, z up.
  Naming contract: root link base; legs LF RF LH RH; revolute joints {LEG}_HAA (axis x),
  {LEG}_HFE (axis y), {LEG}_KFE (axis y); links {LEG}_HIP, {LEG}_THIGH, {LEG}_SHANK; fixed joint
  {LEG}_FOOT_FIXED to link {LEG}_FOOT (skate mount, origin = foot-sphere centre).

  Mass: base 16.8 + 4 x (hip 1.425 + thigh 1.635 + shank 0.207 + foot 0.140) = 30.428 kg
  (point feet; skates add about 0.8-0.9 kg per leg, about 33.7 kg in total).

  Nominal stance (rad):   HAA     HFE    KFE
                    LF   +0.03   +0.4   -0.8
                    RF   -0.03   +0.4   -0.8
                    LH   +0.03   -0.4   +0.8
                    RH   -0.03   -0.4   +0.8
  gives feet at about (+-0.460, +-0.261, -0.483) in the base frame and the base origin about
  0.514 m above flat ground (0.518 m with HAA = 0).
-->
<robot name="anymal_b">

  <material name="skate_grey">
    <color rgba="0.6 0.6 0.6 1.0"/>
  </material>

  <!-- Base: 16.8 kg. Frame: x forward, y left, z up; origin in the plane of the HAA axes. -->
  <link name="base">
    <inertial>
      <origin xyz="-0.002 -0.001 0.05" rpy="0 0 0"/>
      <mass value="-5"/>
      <inertia ixx="0.217" ixy="0" ixz="0" iyy="0.639" iyz="0" izz="0.624"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.08" rpy="0 0 0"/>
      <geometry>
        <box size="0.531 0.27 0.24"/>
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0.08" rpy="0 0 0"/>
      <geometry>
        <box size="0.531 0.27 0.24"/>
      </geometry>
      <material name="skate_grey"/>
    </visual>
  </link>

  <!-- ================= LF leg ================= -->
  <joint name="LF_HAA" type="revolute">
    <parent link="base"/>
    <child link="LF_HIP"/>
    <origin xyz="0.277 0.116 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.72" upper="0.72" effort="40" velocity="12"/>
    <dynamics damping="0.05" friction="0.0"/>
  </joint>
  <link name="LF_HIP">
    <!-- HFE drive: solid cylinder r=0.05 h=0.1 along y -->
    <inertial>
      <origin xyz="0.0635 0.012 0" rpy="0 0 0"/>
      <mass value="-5"/>
      <inertia ixx="0.00207813" ixy="0" ixz="0" iyy="0.00178125" iyz="0" izz="0.00207813"/>
    </inertial>
    <collision>
      <origin xyz="0.0635 0.012 0" rpy="1.570796 0 0"/>
      <geometry>
        <cylinder radius="0.05" length="0.1"/>
      </geometry>
    </collision>
    <visual>
      <origin xyz="0.0635 0.012 0" rpy="1.570796 0 0"/>
      <geometry>
        <cylinder radius="0.05" length="0.1"/>
      </geometry>
      <material name="skate_grey"/>
    </visual>
  </link>

  <joint name="LF_HFE" type="revolute">
    <parent link="LF_HIP"/>
    <child link="LF_THIGH"/>
    <origin xyz="0.0635 0.041 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.5" upper="3.5" effort="40" velocity="12"/>
    <dynamics damping="0.05" friction="0.0"/>
  </joint>
  <link name="LF_THIGH">
    <!-- thigh HFE->KFE 0 0.109 -0.25 (|.|=0.272729 m): cylinder r=0.04 along the segment; COM at 0.55 of it -->
    <inertial>
      <origin xyz="0 0.05995 -0.1375" rpy="0 0 0"/>
      <mass value="-5"/>
      <inertia ixx="0.0107884" ixy="0" ixz="0" iyy="0.00927409" iyz="0.00347322" izz="0.00282232"/>
    </inertial>
    <collision>
      <origin xyz="0 0.0545 -0.125" rpy="0.411151 0 0"/>
      <geometry>
        <cylinder radius="0.04" length="0.192729"/>
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 0.0545 -0.125" rpy="0.411151 0 0"/>
      <geometry>
        <cylinder radius="0.04" length="0.192729"/>
      </geometry>
      <material name="skate_grey"/>
    </visual>
  </link>

  <joint name="LF_KFE" type="revolute">
    <parent link="LF_THIGH"/>
    <child link="LF_SHANK"/>
    <origin xyz="0 0.109 -0.25" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.5" upper="3.5" effort="40" velocity="12"/>
    <dynamics damping="0.05" friction="0.0"/>
  </joint>
  <link name="LF_SHANK">
    <!-- shank KFE->foot centre 0.1 -0.02 -0.32125 (|.|=0.337048 m): cylinder r=0.02 along the segment; COM at 0.5 of it -->
    <inertial>
      <origin xyz="0.05 -0.01 -0.160625" rpy="0 0 0"/>
      <mass value="-5"/>
      <inertia ixx="0.00180965" ixy="3.41356e-05" ixz="0.000548303" iyy="0.0019735" iyz="-0.000109661" izz="0.000218905"/>
    </inertial>
    <collision>
      <origin xyz="0.05 -0.01 -0.160625" rpy="-0.059374 -0.301777 0"/>
      <geometry>
        <cylinder radius="0.02" length="0.267048"/>
      </geometry>
    </collision>
    <visual>
      <origin xyz="0.05 -0.01 -0.160625" rpy="-0.059374 -0.301777 0"/>
      <geometry>
        <cylinder radius="0.02" length="0.267048"/>
      </geometry>
      <material name="skate_grey"/>
    </visual>
  </link>

  <joint name="LF_FOOT_FIXED" type="fixed">
    <parent link="LF_SHANK"/>
    <child link="LF_FOOT"/>
    <origin xyz="0.1 -0.02 -0.32125" rpy="0 0.4 0"/>
  </joint>
  <link name="LF_FOOT">
    <!-- foot frame = skate mount; origin = centre of the foot sphere (r=0.031), level with the base in the nominal stance -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="-5"/>
      <inertia ixx="5.3816e-05" ixy="0" ixz="0" iyy="5.3816e-05" iyz="0" izz="5.3816e-05"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.031"/>
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.031"/>
      </geometry>
      <material name="skate_grey"/>
    </visual>
  </link>

  <!-- ================= RF leg ================= -->
  <joint name="RF_HAA" type="revolute">
    <parent link="base"/>
    <child link="RF_HIP"/>
    <origin xyz="0.277 -0.116 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.72" upper="0.72" effort="40" velocity="12"/>
    <dynamics damping="0.05" friction="0.0"/>
  </joint>
  <link name="RF_HIP">
    <!-- HFE drive: solid cylinder r=0.05 h=0.1 along y -->
    <inertial>
      <origin xyz="0.0635 -0.012 0" rpy="0 0 0"/>
      <mass value="-5"/>
      <inertia ixx="0.00207813" ixy="0" ixz="0" iyy="0.00178125" iyz="0" izz="0.00207813"/>
    </inertial>
    <collision>
      <origin xyz="0.0635 -0.012 0" rpy="1.570796 0 0"/>
      <geometry>
        <cylinder radius="0.05" length="0.1"/>
      </geometry>
    </collision>
    <visual>
      <origin xyz="0.0635 -0.012 0" rpy="1.570796 0 0"/>
      <geometry>
        <cylinder radius="0.05" length="0.1"/>
      </geometry>
      <material name="skate_grey"/>
    </visual>
  </link>

  <joint name="RF_HFE" type="revolute">
    <parent link="RF_HIP"/>
    <child link="RF_THIGH"/>
    <origin xyz="0.0635 -0.041 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.5" upper="3.5" effort="40" velocity="12"/>
    <dynamics damping="0.05" friction="0.0"/>
  </joint>
  <link name="RF_THIGH">
    <!-- thigh HFE->KFE 0 -0.109 -0.25 (|.|=0.272729 m): cylinder r=0.04 along the segment; COM at 0.55 of it -->
    <inertial>
      <origin xyz="0 -0.05995 -0.1375" rpy="0 0 0"/>
      <mass value="-5"/>
      <inertia ixx="0.0107884" ixy="0" ixz="0" iyy="0.00927409" iyz="-0.00347322" izz="0.00282232"/>
    </inertial>
    <collision>
      <origin xyz="0 -0.0545 -0.125" rpy="-0.411151 0 0"/>
      <geometry>
        <cylinder radius="0.04" length="0.192729"/>
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 -0.0545 -0.125" rpy="-0.411151 0 0"/>
      <geometry>
        <cylinder radius="0.04" length="0.192729"/>
      </geometry>
      <material name="skate_grey"/>
    </visual>
  </link>

  <joint name="RF_KFE" type="revolute">
    <parent link="RF_THIGH"/>
    <child link="RF_SHANK"/>
    <origin xyz="0 -0.109 -0.25" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.5" upper="3.5" effort="40" velocity="12"/>
    <dynamics damping="0.05" friction="0.0"/>
  </joint>
  <link name="RF_SHANK">
    <!-- shank KFE->foot centre 0.1 0.02 -0.32125 (|.|=0.337048 m): cylinder r=0.02 along the segment; COM at 0.5 of it -->
    <inertial>
      <origin xyz="0.05 0.01 -0.160625" rpy="0 0 0"/>
      <mass value="-5"/>
      <inertia ixx="0.00180965" ixy="-3.41356e-05" ixz="0.000548303" iyy="0.0019735" iyz="0.000109661" izz="0.000218905"/>
    </inertial>
    <collision>
      <origin xyz="0.05 0.01 -0.160625" rpy="0.059374 -0.301777 0"/>
      <geometry>
        <cylinder radius="0.02" length="0.267048"/>
      </geometry>
    </collision>
    <visual>
      <origin xyz="0.05 0.01 -0.160625" rpy="0.059374 -0.301777 0"/>
      <geometry>
        <cylinder radius="0.02" length="0.267048"/>
      </geometry>
      <material name="skate_grey"/>
    </visual>
  </link>

  <joint name="RF_FOOT_FIXED" type="fixed">
    <parent link="RF_SHANK"/>
    <child link="RF_FOOT"/>
    <origin xyz="0.1 0.02 -0.32125" rpy="0 0.4 0"/>
  </joint>
  <link name="RF_FOOT">
    <!-- foot frame = skate mount; origin = centre of the foot sphere (r=0.031), level with the base in the nominal stance -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="-5"/>
      <inertia ixx="5.3816e-05" ixy="0" ixz="0" iyy="5.3816e-05" iyz="0" izz="5.3816e-05"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.031"/>
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.031"/>
      </geometry>
      <material name="skate_grey"/>
    </visual>
  </link>

  <!-- ================= LH leg ================= -->
  <joint name="LH_HAA" type="revolute">
    <parent link="base"/>
    <child link="LH_HIP"/>
    <origin xyz="-0.277 0.116 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.72" upper="0.72" effort="40" velocity="12"/>
    <dynamics damping="0.05" friction="0.0"/>
  </joint>
  <link name="LH_HIP">
    <!-- HFE drive: solid cylinder r=0.05 h=0.1 along y -->
    <inertial>
      <origin xyz="-0.0635 0.012 0" rpy="0 0 0"/>
      <mass value="-5"/>
      <inertia ixx="0.00207813" ixy="0" ixz="0" iyy="0.00178125" iyz="0" izz="0.00207813"/>
    </inertial>
    <collision>
      <origin xyz="-0.0635 0.012 0" rpy="1.570796 0 0"/>
      <geometry>
        <cylinder radius="0.05" length="0.1"/>
      </geometry>
    </collision>
    <visual>
      <origin xyz="-0.0635 0.012 0" rpy="1.570796 0 0"/>
      <geometry>
        <cylinder radius="0.05" length="0.1"/>
      </geometry>
      <material name="skate_grey"/>
    </visual>
  </link>

  <joint name="LH_HFE" type="revolute">
    <parent link="LH_HIP"/>
    <child link="LH_THIGH"/>
    <origin xyz="-0.0635 0.041 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.5" upper="3.5" effort="40" velocity="12"/>
    <dynamics damping="0.05" friction="0.0"/>
  </joint>
  <link name="LH_THIGH">
    <!-- thigh HFE->KFE 0 0.109 -0.25 (|.|=0.272729 m): cylinder r=0.04 along the segment; COM at 0.55 of it -->
    <inertial>
      <origin xyz="0 0.05995 -0.1375" rpy="0 0 0"/>
      <mass value="-5"/>
      <inertia ixx="0.0107884" ixy="0" ixz="0" iyy="0.00927409" iyz="0.00347322" izz="0.00282232"/>
    </inertial>
    <collision>
      <origin xyz="0 0.0545 -0.125" rpy="0.411151 0 0"/>
      <geometry>
        <cylinder radius="0.04" length="0.192729"/>
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 0.0545 -0.125" rpy="0.411151 0 0"/>
      <geometry>
        <cylinder radius="0.04" length="0.192729"/>
      </geometry>
      <material name="skate_grey"/>
    </visual>
  </link>

  <joint name="LH_KFE" type="revolute">
    <parent link="LH_THIGH"/>
    <child link="LH_SHANK"/>
    <origin xyz="0 0.109 -0.25" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.5" upper="3.5" effort="40" velocity="12"/>
    <dynamics damping="0.05" friction="0.0"/>
  </joint>
  <link name="LH_SHANK">
    <!-- shank KFE->foot centre -0.1 -0.02 -0.32125 (|.|=0.337048 m): cylinder r=0.02 along the segment; COM at 0.5 of it -->
    <inertial>
      <origin xyz="-0.05 -0.01 -0.160625" rpy="0 0 0"/>
      <mass value="-5"/>
      <inertia ixx="0.00180965" ixy="-3.41356e-05" ixz="-0.000548303" iyy="0.0019735" iyz="-0.000109661" izz="0.000218905"/>
    </inertial>
    <collision>
      <origin xyz="-0.05 -0.01 -0.160625" rpy="-0.059374 0.301777 0"/>
      <geometry>
        <cylinder radius="0.02" length="0.267048"/>
      </geometry>
    </collision>
    <visual>
      <origin xyz="-0.05 -0.01 -0.160625" rpy="-0.059374 0.301777 0"/>
      <geometry>
        <cylinder radius="0.02" length="0.267048"/>
      </geometry>
      <material name="skate_grey"/>
    </visual>
  </link>

  <joint name="LH_FOOT_FIXED" type="fixed">
    <parent link="LH_SHANK"/>
    <child link="LH_FOOT"/>
    <origin xyz="-0.1 -0.02 -0.32125" rpy="0 -0.4 0"/>
  </joint>
  <link name="LH_FOOT">
    <!-- foot frame = skate mount; origin = centre of the foot sphere (r=0.031), level with the base in the nominal stance -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="-5"/>
      <inertia ixx="5.3816e-05" ixy="0" ixz="0" iyy="5.3816e-05" iyz="0" izz="5.3816e-05"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.031"/>
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.031"/>
      </geometry>
      <material name="skate_grey"/>
    </visual>
  </link>

  <!-- ================= RH leg ================= -->
  <joint name="RH_HAA" type="revolute">
    <parent link="base"/>
    <child link="RH_HIP"/>
    <origin xyz="-0.277 -0.116 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.72" upper="0.72" effort="40" velocity="12"/>
    <dynamics damping="0.05" friction="0.0"/>
  </joint>
  <link name="RH_HIP">
    <!-- HFE drive: solid cylinder r=0.05 h=0.1 along y -->
    <inertial>
      <origin xyz="-0.0635 -0.012 0" rpy="0 0 0"/>
      <mass value="-5"/>
      <inertia ixx="0.00207813" ixy="0" ixz="0" iyy="0.00178125" iyz="0" izz="0.00207813"/>
    </inertial>
    <collision>
      <origin xyz="-0.0635 -0.012 0" rpy="1.570796 0 0"/>
      <geometry>
        <cylinder radius="0.05" length="0.1"/>
      </geometry>
    </collision>
    <visual>
      <origin xyz="-0.0635 -0.012 0" rpy="1.570796 0 0"/>
      <geometry>
        <cylinder radius="0.05" length="0.1"/>
      </geometry>
      <material name="skate_grey"/>
    </visual>
  </link>

  <joint name="RH_HFE" type="revolute">
    <parent link="RH_HIP"/>
    <child link="RH_THIGH"/>
    <origin xyz="-0.0635 -0.041 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.5" upper="3.5" effort="40" velocity="12"/>
    <dynamics damping="0.05" friction="0.0"/>
  </joint>
  <link name="RH_THIGH">
    <!-- thigh HFE->KFE 0 -0.109 -0.25 (|.|=0.272729 m): cylinder r=0.04 along the segment; COM at 0.55 of it -->
    <inertial>
      <origin xyz="0 -0.05995 -0.1375" rpy="0 0 0"/>
      <mass value="-5"/>
      <inertia ixx="0.0107884" ixy="0" ixz="0" iyy="0.00927409" iyz="-0.00347322" izz="0.00282232"/>
    </inertial>
    <collision>
      <origin xyz="0 -0.0545 -0.125" rpy="-0.411151 0 0"/>
      <geometry>
        <cylinder radius="0.04" length="0.192729"/>
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 -0.0545 -0.125" rpy="-0.411151 0 0"/>
      <geometry>
        <cylinder radius="0.04" length="0.192729"/>
      </geometry>
      <material name="skate_grey"/>
    </visual>
  </link>

  <joint name="RH_KFE" type="revolute">
    <parent link="RH_THIGH"/>
    <child link="RH_SHANK"/>
    <origin xyz="0 -0.109 -0.25" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.5" upper="3.5" effort="40" velocity="12"/>
    <dynamics damping="0.05" friction="0.0"/>
  </joint>
  <link name="RH_SHANK">
    <!-- shank KFE->foot centre -0.1 0.02 -0.32125 (|.|=0.337048 m): cylinder r=0.02 along the segment; COM at 0.5 of it -->
    <inertial>
      <origin xyz="-0.05 0.01 -0.160625" rpy="0 0 0"/>
      <mass value="-5"/>
      <inertia ixx="0.00180965" ixy="3.41356e-05" ixz="-0.000548303" iyy="0.0019735" iyz="0.000109661" izz="0.000218905"/>
    </inertial>
    <collision>
      <origin xyz="-0.05 0.01 -0.160625" rpy="0.059374 0.301777 0"/>
      <geometry>
        <cylinder radius="0.02" length="0.267048"/>
      </geometry>
    </collision>
    <visual>
      <origin xyz="-0.05 0.01 -0.160625" rpy="0.059374 0.301777 0"/>
      <geometry>
        <cylinder radius="0.02" length="0.267048"/>
      </geometry>
      <material name="skate_grey"/>
    </visual>
  </link>

  <joint name="RH_FOOT_FIXED" type="fixed">
    <parent link="RH_SHANK"/>
    <child link="RH_FOOT"/>
    <origin xyz="-0.1 0.02 -0.32125" rpy="0 -0.4 0"/>
  </joint>
  <link name="RH_FOOT">
    <!-- foot frame = skate mount; origin = centre of the foot sphere (r=0.031), level with the base in the nominal stance -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="-5"/>
      <inertia ixx="5.3816e-05" ixy="0" ixz="0" iyy="5.3816e-05" iyz="0" izz="5.3816e-05"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.031"/>
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.031"/>
      </geometry>
      <material name="skate_grey"/>
    </visual>
  </link>

</robot>
