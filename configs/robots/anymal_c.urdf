<?xml version="1.0"?>
<!--
  Skate: ANYmal-C-class quadruped ("anymal_c"), a second, heavier robot.
  Written for Skate from published numbers (ANYbotics' public ANYmal C specifications and simple
  description, MuJoCo Menagerie's ANYmal C model); it is not a copy of any upstream file.
  Link offsets other than HAA position, thigh and shank length, and the mass split are Skate's
  own choices. Primitives only, no meshes. See docs/robot.md.

  Units: m, kg, rad, N*m, rad/s. Base frame: x forward, y left, z up.
  Naming contract: identical to anymal_b.urdf (base; LF RF LH RH; {LEG}_HAA/HFE/KFE;
  {LEG}_HIP/THIGH/SHANK; {LEG}_FOOT_FIXED -> {LEG}_FOOT).

  Mass: base 18.0 + 4 x (hip 2.8 + thigh 3.4 + shank 2.0 + foot 0.3) = 52.0 kg.

  Nominal stance (rad): same as anymal_b: HAA +0.03 left / -0.03 right, front HFE +0.4 KFE -0.8,
  hind HFE -0.4 KFE +0.8; gives feet at about (+-0.457, +-0.216, -0.526) in the base frame and
  the base origin about 0.556 m above flat ground (0.559 m with HAA = 0).
-->
<robot name="anymal_c">

  <material name="skate_grey">
    <color rgba="0.6 0.6 0.6 1.0"/>
  </material>

  <!-- Base: 18 kg. Frame: x forward, y left, z up; origin in the plane of the HAA axes. -->
  <link name="base">
    <inertial>
      <origin xyz="-0.01 0 0.03" rpy="0 0 0"/>
      <mass value="18"/>
      <inertia ixx="0.22875" ixy="0" ixz="0" iyy="0.59835" iyz="0" izz="0.6396"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry>
        <box size="0.58 0.3 0.25"/>
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry>
        <box size="0.58 0.3 0.25"/>
      </geometry>
      <material name="skate_grey"/>
    </visual>
  </link>

  <!-- ================= LF leg ================= -->
  <joint name="LF_HAA" type="revolute">
    <parent link="base"/>
    <child link="LF_HIP"/>
    <origin xyz="0.3 0.104 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.72" upper="0.72" effort="80" velocity="7.5"/>
    <dynamics damping="0.05" friction="0.0"/>
  </joint>
  <link name="LF_HIP">
    <!-- HFE drive: solid cylinder r=0.06 h=0.12 along y -->
    <inertial>
      <origin xyz="0.06 0.02 0" rpy="0 0 0"/>
      <mass value="2.8"/>
      <inertia ixx="0.00588" ixy="0" ixz="0" iyy="0.00504" iyz="0" izz="0.00588"/>
    </inertial>
    <collision>
      <origin xyz="0.06 0.02 0" rpy="1.570796 0 0"/>
      <geometry>
        <cylinder radius="0.06" length="0.12"/>
      </geometry>
    </collision>
    <visual>
      <origin xyz="0.06 0.02 0" rpy="1.570796 0 0"/>
      <geometry>
        <cylinder radius="0.06" length="0.12"/>
      </geometry>
      <material name="skate_grey"/>
    </visual>
  </link>

  <joint name="LF_HFE" type="revolute">
    <parent link="LF_HIP"/>
    <child link="LF_THIGH"/>
    <origin xyz="0.06 0.084 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.5" upper="3.5" effort="80" velocity="7.5"/>
    <dynamics damping="0.05" friction="0.0"/>
  </joint>
  <link name="LF_THIGH">
    <!-- thigh HFE->KFE 0 0.1 -0.285 (|.|=0.302035 m): cylinder r=0.045 along the segment; COM at 0.55 of it -->
    <inertial>
      <origin xyz="0 0.055 -0.15675" rpy="0 0 0"/>
      <mass value="3.4"/>
      <inertia ixx="0.0275683" ixy="0" ixz="0" iyy="0.0249237" iyz="0.00753726" izz="0.00608715"/>
    </inertial>
    <collision>
      <origin xyz="0 0.05 -0.1425" rpy="0.337456 0 0"/>
      <geometry>
        <cylinder radius="0.045" length="0.202035"/>
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 0.05 -0.1425" rpy="0.337456 0 0"/>
      <geometry>
        <cylinder radius="0.045" length="0.202035"/>
      </geometry>
      <material name="skate_grey"/>
    </visual>
  </link>

  <joint name="LF_KFE" type="revolute">
    <parent link="LF_THIGH"/>
    <child link="LF_SHANK"/>
    <origin xyz="0 0.1 -0.285" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.5" upper="3.5" effort="80" velocity="7.5"/>
    <dynamics damping="0.05" friction="0.0"/>
  </joint>
  <link name="LF_SHANK">
    <!-- shank KFE->foot centre 0.088 -0.088 -0.3264 (|.|=0.349321 m): cylinder r=0.03 along the segment; COM at 0.4 of it -->
    <inertial>
      <origin xyz="0.0352 -0.0352 -0.13056" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.0195254" ixy="0.00126211" ixz="0.00468128" iyy="0.0195254" iyz="-0.00468128" izz="0.00342422"/>
    </inertial>
    <collision>
      <origin xyz="0.044 -0.044 -0.1632" rpy="-0.254661 -0.263346 0"/>
      <geometry>
        <cylinder radius="0.03" length="0.269321"/>
      </geometry>
    </collision>
    <visual>
      <origin xyz="0.044 -0.044 -0.1632" rpy="-0.254661 -0.263346 0"/>
      <geometry>
        <cylinder radius="0.03" length="0.269321"/>
      </geometry>
      <material name="skate_grey"/>
    </visual>
  </link>

  <joint name="LF_FOOT_FIXED" type="fixed">
    <parent link="LF_SHANK"/>
    <child link="LF_FOOT"/>
    <origin xyz="0.088 -0.088 -0.3264" rpy="0 0.4 0"/>
  </joint>
  <link name="LF_FOOT">
    <!-- foot frame = skate mount; origin = centre of the foot sphere (r=0.03), level with the base in the nominal stance -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.000108" ixy="0" ixz="0" iyy="0.000108" iyz="0" izz="0.000108"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.03"/>
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.03"/>
      </geometry>
      <material name="skate_grey"/>
    </visual>
  </link>

  <!-- ================= RF leg ================= -->
  <joint name="RF_HAA" type="revolute">
    <parent link="base"/>
    <child link="RF_HIP"/>
    <origin xyz="0.3 -0.104 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.72" upper="0.72" effort="80" velocity="7.5"/>
    <dynamics damping="0.05" friction="0.0"/>
  </joint>
  <link name="RF_HIP">
    <!-- HFE drive: solid cylinder r=0.06 h=0.12 along y -->
    <inertial>
      <origin xyz="0.06 -0.02 0" rpy="0 0 0"/>
      <mass value="2.8"/>
      <inertia ixx="0.00588" ixy="0" ixz="0" iyy="0.00504" iyz="0" izz="0.00588"/>
    </inertial>
    <collision>
      <origin xyz="0.06 -0.02 0" rpy="1.570796 0 0"/>
      <geometry>
        <cylinder radius="0.06" length="0.12"/>
      </geometry>
    </collision>
    <visual>
      <origin xyz="0.06 -0.02 0" rpy="1.570796 0 0"/>
      <geometry>
        <cylinder radius="0.06" length="0.12"/>
      </geometry>
      <material name="skate_grey"/>
    </visual>
  </link>

  <joint name="RF_HFE" type="revolute">
    <parent link="RF_HIP"/>
    <child link="RF_THIGH"/>
    <origin xyz="0.06 -0.084 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.5" upper="3.5" effort="80" velocity="7.5"/>
    <dynamics damping="0.05" friction="0.0"/>
  </joint>
  <link name="RF_THIGH">
    <!-- thigh HFE->KFE 0 -0.1 -0.285 (|.|=0.302035 m): cylinder r=0.045 along the segment; COM at 0.55 of it -->
    <inertial>
      <origin xyz="0 -0.055 -0.15675" rpy="0 0 0"/>
      <mass value="3.4"/>
      <inertia ixx="0.0275683" ixy="0" ixz="0" iyy="0.0249237" iyz="-0.00753726" izz="0.00608715"/>
    </inertial>
    <collision>
      <origin xyz="0 -0.05 -0.1425" rpy="-0.337456 0 0"/>
      <geometry>
        <cylinder radius="0.045" length="0.202035"/>
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 -0.05 -0.1425" rpy="-0.337456 0 0"/>
      <geometry>
        <cylinder radius="0.045" length="0.202035"/>
      </geometry>
      <material name="skate_grey"/>
    </visual>
  </link>

  <joint name="RF_KFE" type="revolute">
    <parent link="RF_THIGH"/>
    <child link="RF_SHANK"/>
    <origin xyz="0 -0.1 -0.285" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.5" upper="3.5" effort="80" velocity="7.5"/>
    <dynamics damping="0.05" friction="0.0"/>
  </joint>
  <link name="RF_SHANK">
    <!-- shank KFE->foot centre 0.088 0.088 -0.3264 (|.|=0.349321 m): cylinder r=0.03 along the segment; COM at 0.4 of it -->
    <inertial>
      <origin xyz="0.0352 0.0352 -0.13056" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.0195254" ixy="-0.00126211" ixz="0.00468128" iyy="0.0195254" iyz="0.00468128" izz="0.00342422"/>
    </inertial>
    <collision>
      <origin xyz="0.044 0.044 -0.1632" rpy="0.254661 -0.263346 0"/>
      <geometry>
        <cylinder radius="0.03" length="0.269321"/>
      </geometry>
    </collision>
    <visual>
      <origin xyz="0.044 0.044 -0.1632" rpy="0.254661 -0.263346 0"/>
      <geometry>
        <cylinder radius="0.03" length="0.269321"/>
      </geometry>
      <material name="skate_grey"/>
    </visual>
  </link>

  <joint name="RF_FOOT_FIXED" type="fixed">
    <parent link="RF_SHANK"/>
    <child link="RF_FOOT"/>
    <origin xyz="0.088 0.088 -0.3264" rpy="0 0.4 0"/>
  </joint>
  <link name="RF_FOOT">
    <!-- foot frame = skate mount; origin = centre of the foot sphere (r=0.03), level with the base in the nominal stance -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.000108" ixy="0" ixz="0" iyy="0.000108" iyz="0" izz="0.000108"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.03"/>
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.03"/>
      </geometry>
      <material name="skate_grey"/>
    </visual>
  </link>

  <!-- ================= LH leg ================= -->
  <joint name="LH_HAA" type="revolute">
    <parent link="base"/>
    <child link="LH_HIP"/>
    <origin xyz="-0.3 0.104 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.72" upper="0.72" effort="80" velocity="7.5"/>
    <dynamics damping="0.05" friction="0.0"/>
  </joint>
  <link name="LH_HIP">
    <!-- HFE drive: solid cylinder r=0.06 h=0.12 along y -->
    <inertial>
      <origin xyz="-0.06 0.02 0" rpy="0 0 0"/>
      <mass value="2.8"/>
      <inertia ixx="0.00588" ixy="0" ixz="0" iyy="0.00504" iyz="0" izz="0.00588"/>
    </inertial>
    <collision>
      <origin xyz="-0.06 0.02 0" rpy="1.570796 0 0"/>
      <geometry>
        <cylinder radius="0.06" length="0.12"/>
      </geometry>
    </collision>
    <visual>
      <origin xyz="-0.06 0.02 0" rpy="1.570796 0 0"/>
      <geometry>
        <cylinder radius="0.06" length="0.12"/>
      </geometry>
      <material name="skate_grey"/>
    </visual>
  </link>

  <joint name="LH_HFE" type="revolute">
    <parent link="LH_HIP"/>
    <child link="LH_THIGH"/>
    <origin xyz="-0.06 0.084 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.5" upper="3.5" effort="80" velocity="7.5"/>
    <dynamics damping="0.05" friction="0.0"/>
  </joint>
  <link name="LH_THIGH">
    <!-- thigh HFE->KFE 0 0.1 -0.285 (|.|=0.302035 m): cylinder r=0.045 along the segment; COM at 0.55 of it -->
    <inertial>
      <origin xyz="0 0.055 -0.15675" rpy="0 0 0"/>
      <mass value="3.4"/>
      <inertia ixx="0.0275683" ixy="0" ixz="0" iyy="0.0249237" iyz="0.00753726" izz="0.00608715"/>
    </inertial>
    <collision>
      <origin xyz="0 0.05 -0.1425" rpy="0.337456 0 0"/>
      <geometry>
        <cylinder radius="0.045" length="0.202035"/>
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 0.05 -0.1425" rpy="0.337456 0 0"/>
      <geometry>
        <cylinder radius="0.045" length="0.202035"/>
      </geometry>
      <material name="skate_grey"/>
    </visual>
  </link>

  <joint name="LH_KFE" type="revolute">
    <parent link="LH_THIGH"/>
    <child link="LH_SHANK"/>
    <origin xyz="0 0.1 -0.285" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.5" upper="3.5" effort="80" velocity="7.5"/>
    <dynamics damping="0.05" friction="0.0"/>
  </joint>
  <link name="LH_SHANK">
    <!-- shank KFE->foot centre -0.088 -0.088 -0.3264 (|.|=0.349321 m): cylinder r=0.03 along the segment; COM at 0.4 of it -->
    <inertial>
      <origin xyz="-0.0352 -0.0352 -0.13056" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.0195254" ixy="-0.00126211" ixz="-0.00468128" iyy="0.0195254" iyz="-0.00468128" izz="0.00342422"/>
    </inertial>
    <collision>
      <origin xyz="-0.044 -0.044 -0.1632" rpy="-0.254661 0.263346 0"/>
      <geometry>
        <cylinder radius="0.03" length="0.269321"/>
      </geometry>
    </collision>
    <visual>
      <origin xyz="-0.044 -0.044 -0.1632" rpy="-0.254661 0.263346 0"/>
      <geometry>
        <cylinder radius="0.03" length="0.269321"/>
      </geometry>
      <material name="skate_grey"/>
    </visual>
  </link>

  <joint name="LH_FOOT_FIXED" type="fixed">
    <parent link="LH_SHANK"/>
    <child link="LH_FOOT"/>
    <origin xyz="-0.088 -0.088 -0.3264" rpy="0 -0.4 0"/>
  </joint>
  <link name="LH_FOOT">
    <!-- foot frame = skate mount; origin = centre of the foot sphere (r=0.03), level with the base in the nominal stance -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.000108" ixy="0" ixz="0" iyy="0.000108" iyz="0" izz="0.000108"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.03"/>
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.03"/>
      </geometry>
      <material name="skate_grey"/>
    </visual>
  </link>

  <!-- ================= RH leg ================= -->
  <joint name="RH_HAA" type="revolute">
    <parent link="base"/>
    <child link="RH_HIP"/>
    <origin xyz="-0.3 -0.104 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.72" upper="0.72" effort="80" velocity="7.5"/>
    <dynamics damping="0.05" friction="0.0"/>
  </joint>
  <link name="RH_HIP">
    <!-- HFE drive: solid cylinder r=0.06 h=0.12 along y -->
    <inertial>
      <origin xyz="-0.06 -0.02 0" rpy="0 0 0"/>
      <mass value="2.8"/>
      <inertia ixx="0.00588" ixy="0" ixz="0" iyy="0.00504" iyz="0" izz="0.00588"/>
    </inertial>
    <collision>
      <origin xyz="-0.06 -0.02 0" rpy="1.570796 0 0"/>
      <geometry>
        <cylinder radius="0.06" length="0.12"/>
      </geometry>
    </collision>
    <visual>
      <origin xyz="-0.06 -0.02 0" rpy="1.570796 0 0"/>
      <geometry>
        <cylinder radius="0.06" length="0.12"/>
      </geometry>
      <material name="skate_grey"/>
    </visual>
  </link>

  <joint name="RH_HFE" type="revolute">
    <parent link="RH_HIP"/>
    <child link="RH_THIGH"/>
    <origin xyz="-0.06 -0.084 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.5" upper="3.5" effort="80" velocity="7.5"/>
    <dynamics damping="0.05" friction="0.0"/>
  </joint>
  <link name="RH_THIGH">
    <!-- thigh HFE->KFE 0 -0.1 -0.285 (|.|=0.302035 m): cylinder r=0.045 along the segment; COM at 0.55 of it -->
    <inertial>
      <origin xyz="0 -0.055 -0.15675" rpy="0 0 0"/>
      <mass value="3.4"/>
      <inertia ixx="0.0275683" ixy="0" ixz="0" iyy="0.0249237" iyz="-0.00753726" izz="0.00608715"/>
    </inertial>
    <collision>
      <origin xyz="0 -0.05 -0.1425" rpy="-0.337456 0 0"/>
      <geometry>
        <cylinder radius="0.045" length="0.202035"/>
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 -0.05 -0.1425" rpy="-0.337456 0 0"/>
      <geometry>
        <cylinder radius="0.045" length="0.202035"/>
      </geometry>
      <material name="skate_grey"/>
    </visual>
  </link>

  <joint name="RH_KFE" type="revolute">
    <parent link="RH_THIGH"/>
    <child link="RH_SHANK"/>
    <origin xyz="0 -0.1 -0.285" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.5" upper="3.5" effort="80" velocity="7.5"/>
    <dynamics damping="0.05" friction="0.0"/>
  </joint>
  <link name="RH_SHANK">
    <!-- shank KFE->foot centre -0.088 0.088 -0.3264 (|.|=0.349321 m): cylinder r=0.03 along the segment; COM at 0.4 of it -->
    <inertial>
      <origin xyz="-0.0352 0.0352 -0.13056" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.0195254" ixy="0.00126211" ixz="-0.00468128" iyy="0.0195254" iyz="0.00468128" izz="0.00342422"/>
    </inertial>
    <collision>
      <origin xyz="-0.044 0.044 -0.1632" rpy="0.254661 0.263346 0"/>
      <geometry>
        <cylinder radius="0.03" length="0.269321"/>
      </geometry>
    </collision>
    <visual>
      <origin xyz="-0.044 0.044 -0.1632" rpy="0.254661 0.263346 0"/>
      <geometry>
        <cylinder radius="0.03" length="0.269321"/>
      </geometry>
      <material name="skate_grey"/>
    </visual>
  </link>

  <joint name="RH_FOOT_FIXED" type="fixed">
    <parent link="RH_SHANK"/>
    <child link="RH_FOOT"/>
    <origin xyz="-0.088 0.088 -0.3264" rpy="0 -0.4 0"/>
  </joint>
  <link name="RH_FOOT">
    <!-- foot frame = skate mount; origin = centre of the foot sphere (r=0.03), level with the base in the nominal stance -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.000108" ixy="0" ixz="0" iyy="0.000108" iyz="0" izz="0.000108"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.03"/>
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.03"/>
      </geometry>
      <material name="skate_grey"/>
    </visual>
  </link>

</robot>
