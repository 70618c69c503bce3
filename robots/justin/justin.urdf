<?xml version="1.0"?>
<!-- A Justin-class humanoid upper body (DLR Rollin' Justin: two 7-DOF LWR-III-class arms on a
     torso) for rnsplan's flexible-base control missions (docs/justin.md). Link masses are the
     public ones (arm links 2.64, 2.33, 2.29, 2.20, 0.70, 1.67, 0.27 kg; torso links 4.55, 5.47,
     2.93, 5.76 kg). Kinematics are rnsplan's own simplified layout with LWR-III lengths (upper
     arm 0.40 m, forearm 0.39 m): every arm joint axis is the local z (along the arm: joints 1, 3,
     5, 7) or the local x (across it: joints 2, 4, 6), all frames aligned at q = 0. The arms are
     mounted on the chest tilted down by pi/6: joint 2 at +-pi/6 puts an arm horizontal. Inertias
     are solid cylinders of radius 0.06 m over each link's length. Torso: yaw, pitch, pitch; the
     fourth (cable-coupled) torso joint is modelled as fixed at its upright position, see
     docs/justin.md. Hands and head are left out (their public inertias are placeholders). The
     mobile platform (base_link, on the springs) is a 60 kg box, an assumption. -->
<robot name="justin">
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.25" rpy="0 0 0"/>
      <mass value="60.0"/>
      <inertia ixx="1.4625" ixy="0" ixz="0" iyy="2.25" iyz="0" izz="2.8125"/>
    </inertial>
  </link>
  <joint name="torso_j1" type="revolute">
    <parent link="base_link"/>
    <child link="torso1"/>
    <origin xyz="0 0 0.69" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.74533" upper="3.31613" velocity="1.0" effort="150"/>
  </joint>
  <link name="torso1">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="4.55"/>
      <inertia ixx="0.0151667" ixy="0" ixz="0" iyy="0.0151667" iyz="0" izz="0.02275"/>
    </inertial>
  </link>
  <joint name="torso_j2" type="revolute">
    <parent link="torso1"/>
    <child link="torso2"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.22173" upper="0.523599" velocity="1.0" effort="300"/>
  </joint>
  <link name="torso2">
    <inertial>
      <origin xyz="0 0 0.15" rpy="0 0 0"/>
      <mass value="5.47"/>
      <inertia ixx="0.0547" ixy="0" ixz="0" iyy="0.0547" iyz="0" izz="0.02735"/>
    </inertial>
  </link>
  <joint name="torso_j3" type="revolute">
    <parent link="torso2"/>
    <child link="torso3"/>
    <origin xyz="0 0 0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5708" upper="1.5708" velocity="1.0" effort="300"/>
  </joint>
  <link name="torso3">
    <inertial>
      <origin xyz="0 0 0.15" rpy="0 0 0"/>
      <mass value="2.93"/>
      <inertia ixx="0.0293" ixy="0" ixz="0" iyy="0.0293" iyz="0" izz="0.01465"/>
    </inertial>
  </link>
  <joint name="torso_j4_coupled" type="fixed">
    <parent link="torso3"/>
    <child link="chest"/>
    <origin xyz="0 0 0.3" rpy="0 0 0"/>
  </joint>
  <link name="chest">
    <inertial>
      <origin xyz="0 0 0.12" rpy="0 0 0"/>
      <mass value="5.76"/>
      <inertia ixx="0.15" ixy="0" ixz="0" iyy="0.0492" iyz="0" izz="0.1392"/>
    </inertial>
  </link>
  <joint name="left_j1" type="revolute">
    <parent link="chest"/>
    <child link="left_arm1"/>
    <origin xyz="0 0.256 0.19" rpy="-2.0943951 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96706" upper="2.96706" velocity="1.9" effort="176"/>
  </joint>
  <link name="left_arm1">
    <inertial>
      <origin xyz="0 0 0.0" rpy="0 0 0"/>
      <mass value="2.64"/>
      <inertia ixx="0.004576" ixy="0" ixz="0" iyy="0.004576" iyz="0" izz="0.004752"/>
    </inertial>
  </link>
  <joint name="left_j2" type="revolute">
    <parent link="left_arm1"/>
    <child link="left_arm2"/>
    <origin xyz="0 0 0.0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.0944" upper="2.0944" velocity="1.9" effort="176"/>
  </joint>
  <link name="left_arm2">
    <inertial>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <mass value="2.33"/>
      <inertia ixx="0.00986367" ixy="0" ixz="0" iyy="0.00986367" iyz="0" izz="0.004194"/>
    </inertial>
  </link>
  <joint name="left_j3" type="revolute">
    <parent link="left_arm2"/>
    <child link="left_arm3"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96706" upper="2.96706" velocity="1.9" effort="100"/>
  </joint>
  <link name="left_arm3">
    <inertial>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <mass value="2.29"/>
      <inertia ixx="0.00969433" ixy="0" ixz="0" iyy="0.00969433" iyz="0" izz="0.004122"/>
    </inertial>
  </link>
  <joint name="left_j4" type="revolute">
    <parent link="left_arm3"/>
    <child link="left_arm4"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.0944" upper="2.0944" velocity="1.9" effort="100"/>
  </joint>
  <link name="left_arm4">
    <inertial>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <mass value="2.2"/>
      <inertia ixx="0.00931333" ixy="0" ixz="0" iyy="0.00931333" iyz="0" izz="0.00396"/>
    </inertial>
  </link>
  <joint name="left_j5" type="revolute">
    <parent link="left_arm4"/>
    <child link="left_arm5"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96706" upper="2.96706" velocity="1.9" effort="100"/>
  </joint>
  <link name="left_arm5">
    <inertial>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <mass value="0.7"/>
      <inertia ixx="0.00273583" ixy="0" ixz="0" iyy="0.00273583" iyz="0" izz="0.00126"/>
    </inertial>
  </link>
  <joint name="left_j6" type="revolute">
    <parent link="left_arm5"/>
    <child link="left_arm6"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.0944" upper="2.0944" velocity="1.9" effort="38"/>
  </joint>
  <link name="left_arm6">
    <inertial>
      <origin xyz="0 0 0.0" rpy="0 0 0"/>
      <mass value="1.67"/>
      <inertia ixx="0.00289467" ixy="0" ixz="0" iyy="0.00289467" iyz="0" izz="0.003006"/>
    </inertial>
  </link>
  <joint name="left_j7" type="revolute">
    <parent link="left_arm6"/>
    <child link="left_arm7"/>
    <origin xyz="0 0 0.19" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96706" upper="2.96706" velocity="1.9" effort="38"/>
  </joint>
  <link name="left_arm7">
    <inertial>
      <origin xyz="0 0 0.039" rpy="0 0 0"/>
      <mass value="0.27"/>
      <inertia ixx="0.00037989" ixy="0" ixz="0" iyy="0.00037989" iyz="0" izz="0.000486"/>
    </inertial>
  </link>
  <joint name="left_flange_joint" type="fixed">
    <parent link="left_arm7"/>
    <child link="left_flange"/>
    <origin xyz="0 0 0.078" rpy="0 0 0"/>
  </joint>
  <link name="left_flange"/>
  <joint name="right_j1" type="revolute">
    <parent link="chest"/>
    <child link="right_arm1"/>
    <origin xyz="0 -0.256 0.19" rpy="2.0943951 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96706" upper="2.96706" velocity="1.9" effort="176"/>
  </joint>
  <link name="right_arm1">
    <inertial>
      <origin xyz="0 0 0.0" rpy="0 0 0"/>
      <mass value="2.64"/>
      <inertia ixx="0.004576" ixy="0" ixz="0" iyy="0.004576" iyz="0" izz="0.004752"/>
    </inertial>
  </link>
  <joint name="right_j2" type="revolute">
    <parent link="right_arm1"/>
    <child link="right_arm2"/>
    <origin xyz="0 0 0.0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.0944" upper="2.0944" velocity="1.9" effort="176"/>
  </joint>
  <link name="right_arm2">
    <inertial>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <mass value="2.33"/>
      <inertia ixx="0.00986367" ixy="0" ixz="0" iyy="0.00986367" iyz="0" izz="0.004194"/>
    </inertial>
  </link>
  <joint name="right_j3" type="revolute">
    <parent link="right_arm2"/>
    <child link="right_arm3"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96706" upper="2.96706" velocity="1.9" effort="100"/>
  </joint>
  <link name="right_arm3">
    <inertial>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <mass value="2.29"/>
      <inertia ixx="0.00969433" ixy="0" ixz="0" iyy="0.00969433" iyz="0" izz="0.004122"/>
    </inertial>
  </link>
  <joint name="right_j4" type="revolute">
    <parent link="right_arm3"/>
    <child link="right_arm4"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.0944" upper="2.0944" velocity="1.9" effort="100"/>
  </joint>
  <link name="right_arm4">
    <inertial>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <mass value="2.2"/>
      <inertia ixx="0.00931333" ixy="0" ixz="0" iyy="0.00931333" iyz="0" izz="0.00396"/>
    </inertial>
  </link>
  <joint name="right_j5" type="revolute">
    <parent link="right_arm4"/>
    <child link="right_arm5"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96706" upper="2.96706" velocity="1.9" effort="100"/>
  </joint>
  <link name="right_arm5">
    <inertial>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <mass value="0.7"/>
      <inertia ixx="0.00273583" ixy="0" ixz="0" iyy="0.00273583" iyz="0" izz="0.00126"/>
    </inertial>
  </link>
  <joint name="right_j6" type="revolute">
    <parent link="right_arm5"/>
    <child link="right_arm6"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.0944" upper="2.0944" velocity="1.9" effort="38"/>
  </joint>
  <link name="right_arm6">
    <inertial>
      <origin xyz="0 0 0.0" rpy="0 0 0"/>
      <mass value="1.67"/>
      <inertia ixx="0.00289467" ixy="0" ixz="0" iyy="0.00289467" iyz="0" izz="0.003006"/>
    </inertial>
  </link>
  <joint name="right_j7" type="revolute">
    <parent link="right_arm6"/>
    <child link="right_arm7"/>
    <origin xyz="0 0 0.19" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96706" upper="2.96706" velocity="1.9" effort="38"/>
  </joint>
  <link name="right_arm7">
    <inertial>
      <origin xyz="0 0 0.039" rpy="0 0 0"/>
      <mass value="0.27"/>
      <inertia ixx="0.00037989" ixy="0" ixz="0" iyy="0.00037989" iyz="0" izz="0.000486"/>
    </inertial>
  </link>
  <joint name="right_flange_joint" type="fixed">
    <parent link="right_arm7"/>
    <child link="right_flange"/>
    <origin xyz="0 0 0.078" rpy="0 0 0"/>
  </joint>
  <link name="right_flange"/>
</robot>
