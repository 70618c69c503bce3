<?xml version="1.0"?>
<!--
sphere7: servicer7 (robots/servicer7/servicer7.urdf: the same bus, panel, wheels, arm kinematics,
masses, inertias and limits) with the arm's collision geometry made of spheres, as the
sphere-approximated arm models of public repositories have it for fast checking. The test robot of
`rnsplan collisions` (README "Collision pairs and SRDF").

Spheres (centre in the link frame, radius): arm_l1 and arm_l2 two of 0.08 m; arm_l3 six of 0.08 m
every 0.15 m along x; arm_l4 five of 0.07 m every 0.15 m along z; arm_l5 one of 0.07 m at z = 0.12 m
(0.03 m below joint 6, on its axis); arm_l6 one of 0.06 m at x = 0.075 m; arm_l7 one of 0.07 m at
x = -0.05 m (the wrist housing, 0.10 m from joint 6 along arm_l6's x, on joint 7's axis) and one of
0.05 m at x = 0.12 m.

By design the spheres of arm_l5 and arm_l7, which are not neighbours (arm_l6 lies between them), overlap
in every configuration: their centres are 0.03 m along joint 6's axis and 0.10 m across it apart, whatever
joints 6 and 7 do, so sqrt(0.03^2 + 0.10^2) = 0.104 m < 0.07 + 0.07 m. A mission with this URDF is refused
("start state in collision") until that pair is disabled: `rnsplan collisions sphere7.urdf -o sphere7.srdf`.
The servicer7 description follows.

servicer7: a ~600 kg on-orbit servicing spacecraft with a 7-DOF arm and three orthogonal reaction
wheels, for rnsplan. Every number is an engineering estimate (no specific spacecraft); solid-body
inertia formulas about each link centroid, CoM at the geometric centre of each link.

Frames: root link "base" (free-floating bus, origin at its geometric centre, no world joint), box
1.6 (x) x 1.4 (y) x 1.5 (z) m. A solar panel "solar_panel_left" (12 kg, 1.0 x 2.0 m, spanning
y = -0.9 .. -2.9 m) is attached to the -y face by the fixed joint solar_panel_left_joint, so the
loader's fixed-joint merging applies: the merged base body (bus + panel, 532 kg) has its CoM at
y = -0.043 m from the base origin.

Joint order (moving, document order): arm_j1 .. arm_j7, rw1, rw2, rw3. Tool frame arm_ee.
The arm's first joint is on the +x face at (0.8, 0, 0.3) m.

Arm (engineering estimate, SSRMS-like joint sequence): roll(x) - yaw(z) - pitch(y) - pitch(y) -
pitch(y) - yaw(z) - roll(x), joint frames parallel to the base at q = 0 (so joint axes are x, y, z).
Offsets 0.2 / 0.2 / 0.9 (upper boom) / 0.8 (lower boom) / 0.15 / 0.15 / 0.2 m: chain length 2.6 m,
shoulder-pitch-to-tool reach 2.2 m. Link masses 10 / 8 / 12 / 10 / 5 / 4 / 4 kg (53 kg), solid
cylinders with CoM at their geometric centres.
Zero pose (q = 0): shoulder links along +x then +z (0.2 m each), upper boom along +x, lower boom
along +z (elbow bent 90 deg), wrist along +z, hand along +x. All links lie in one plane parallel to
x-z; no two joint axes coincide and the arm is not stretched: the 6 x 7 arm Jacobian has rank 6.
Joint limits (engineering estimates): rolls +-170 deg, yaws/pitches +-120 deg, elbow +-150 deg;
velocity 0.2 rad/s (joints 1-4) and 0.3 rad/s (wrist); effort 100 / 100 / 100 / 60 / 30 / 30 / 20 N m,
which gives >= 2.6 rad/s^2 on the outboard inertia about every joint at q = 0 (rigid-body sum of
I + m d^2; largest 37.7 kg m^2, shoulder pitch) and >= 1 rad/s^2 with the arm stretched.

Reaction wheels rw1, rw2, rw3: continuous joints whose parent is the base, axes base x, y, z, rotors
inside the bus at (-0.4, -0.4, -0.4), (0, -0.4, -0.4), (0.4, -0.4, -0.4) m (their collision discs lie
inside the base box: the pairs base/rwN_rotor are adjacent and must not be checked). Rotor 4 kg solid disc,
r = 0.125 m: axial inertia 0.03125 kg m^2; limits 0.1 N m and 700 rad/s (about 22 N m s).
With the arm, the 3 x 10 coupling Hbar has rank 3 (reaction null space dim 7).

Total mass 597 kg (bus 520 + panel 12 + arm 53 + rotors 12).
-->
<robot name="sphere7">

  <!-- Base: engineering estimate, 520 kg bus (dry structure, avionics, propellant, wheel housings), -->
  <!-- uniform box 1.6 x 1.4 x 1.5 m centred on its CoM (unequal sides so no two principal moments coincide). -->
  <link name="base">
    <inertial>
      <!-- solid cuboid: ixx = m (b^2 + c^2)/12 etc. with a, b, c = 1.6, 1.4, 1.5 m -->
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="520"/>
      <inertia ixx="182.4333333" ixy="0" ixz="0" iyy="208.4333333" iyz="0" izz="195.8666667"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="1.6 1.4 1.5"/></geometry>
    </collision>
  </link>

  <!-- Solar panel root (yoke hinge, locked) on the centre of the -y face, y = -0.7 m ("left" seen from -->
  <!-- outside, looking at the arm face). A fixed joint: the loader merges this link into the base body. -->
  <joint name="solar_panel_left_joint" type="fixed">
    <parent link="base"/>
    <child link="solar_panel_left"/>
    <origin xyz="0 -0.7 0" rpy="0 0 0"/>
  </joint>

  <!-- solar_panel_left: engineering estimate, rigid 1.0 x 2.0 m panel, 0.03 m thick, 12 kg (6 kg/m^2 including -->
  <!-- cells, honeycomb substrate, hinge and yoke hardware), panel centre 1.2 m out from the face (0.2 m yoke gap). -->
  <link name="solar_panel_left">
    <inertial>
      <!-- solid cuboid 1.0 x 2.0 x 0.03 m: ixx = m (b^2 + c^2)/12 etc. -->
      <origin xyz="0 -1.2 0" rpy="0 0 0"/>
      <mass value="12"/>
      <inertia ixx="4.0009" ixy="0" ixz="0" iyy="1.0009" iyz="0" izz="5"/>
    </inertial>
    <collision>
      <origin xyz="0 -1.2 0" rpy="0 0 0"/>
      <geometry><box size="1 2 0.03"/></geometry>
    </collision>
  </link>

  <!-- arm_j1 (shoulder roll): on the base +x face (x = 0.8 m), 0.3 m above the centre, axis = face normal. -->
  <!-- limits: +-170 deg, effort 100 N m, velocity 0.2 rad/s (engineering estimates, see header) -->
  <joint name="arm_j1" type="revolute">
    <parent link="base"/>
    <child link="arm_l1"/>
    <origin xyz="0.8 0 0.3" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.967059728" upper="2.967059728" effort="100" velocity="0.2"/>
  </joint>

  <!-- arm_l1: engineering estimate, 10 kg (CFRP tube + joint drive), solid cylinder r = 0.08 m, L = 0.2 m -->
  <!-- along x, CoM at its geometric centre (0.1, 0, 0) m from joint 1. -->
  <link name="arm_l1">
    <inertial>
      <!-- solid cylinder: I_axial = m r^2 / 2, I_transverse = m (3 r^2 + L^2) / 12 -->
      <origin xyz="0.1 0 0" rpy="0 0 0"/>
      <mass value="10"/>
      <inertia ixx="0.032" ixy="0" ixz="0" iyy="0.04933333333" iyz="0" izz="0.04933333333"/>
    </inertial>
    <collision>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.08"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.15 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.08"/></geometry>
    </collision>
  </link>

  <!-- arm_j2 (shoulder yaw), (0.2, 0, 0) m from joint 1 -->
  <!-- limits: +-120 deg, effort 100 N m, velocity 0.2 rad/s (engineering estimates, see header) -->
  <joint name="arm_j2" type="revolute">
    <parent link="arm_l1"/>
    <child link="arm_l2"/>
    <origin xyz="0.2 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.094395102" upper="2.094395102" effort="100" velocity="0.2"/>
  </joint>

  <!-- arm_l2: engineering estimate, 8 kg (CFRP tube + joint drive), solid cylinder r = 0.08 m, L = 0.2 m -->
  <!-- along z, CoM at its geometric centre (0, 0, 0.1) m from joint 2. -->
  <link name="arm_l2">
    <inertial>
      <!-- solid cylinder: I_axial = m r^2 / 2, I_transverse = m (3 r^2 + L^2) / 12 -->
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <mass value="8"/>
      <inertia ixx="0.03946666667" ixy="0" ixz="0" iyy="0.03946666667" iyz="0" izz="0.0256"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><sphere radius="0.08"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.15" rpy="0 0 0"/>
      <geometry><sphere radius="0.08"/></geometry>
    </collision>
  </link>

  <!-- arm_j3 (shoulder pitch (upper boom)), (0, 0, 0.2) m from joint 2 -->
  <!-- limits: +-120 deg, effort 100 N m, velocity 0.2 rad/s (engineering estimates, see header) -->
  <joint name="arm_j3" type="revolute">
    <parent link="arm_l2"/>
    <child link="arm_l3"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.094395102" upper="2.094395102" effort="100" velocity="0.2"/>
  </joint>

  <!-- arm_l3: engineering estimate, 12 kg (CFRP tube + joint drive), solid cylinder r = 0.07 m, L = 0.9 m -->
  <!-- along x, CoM at its geometric centre (0.45, 0, 0) m from joint 3. -->
  <link name="arm_l3">
    <inertial>
      <!-- solid cylinder: I_axial = m r^2 / 2, I_transverse = m (3 r^2 + L^2) / 12 -->
      <origin xyz="0.45 0 0" rpy="0 0 0"/>
      <mass value="12"/>
      <inertia ixx="0.0294" ixy="0" ixz="0" iyy="0.8247" iyz="0" izz="0.8247"/>
    </inertial>
    <collision>
      <origin xyz="0.075 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.08"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.225 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.08"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.375 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.08"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.525 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.08"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.675 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.08"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.825 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.08"/></geometry>
    </collision>
  </link>

  <!-- arm_j4 (elbow pitch (lower boom)), (0.9, 0, 0) m from joint 3 -->
  <!-- limits: +-150 deg, effort 60 N m, velocity 0.2 rad/s (engineering estimates, see header) -->
  <joint name="arm_j4" type="revolute">
    <parent link="arm_l3"/>
    <child link="arm_l4"/>
    <origin xyz="0.9 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.617993878" upper="2.617993878" effort="60" velocity="0.2"/>
  </joint>

  <!-- arm_l4: engineering estimate, 10 kg (CFRP tube + joint drive), solid cylinder r = 0.06 m, L = 0.8 m -->
  <!-- along z, CoM at its geometric centre (0, 0, 0.4) m from joint 4. -->
  <link name="arm_l4">
    <inertial>
      <!-- solid cylinder: I_axial = m r^2 / 2, I_transverse = m (3 r^2 + L^2) / 12 -->
      <origin xyz="0 0 0.4" rpy="0 0 0"/>
      <mass value="10"/>
      <inertia ixx="0.5423333333" ixy="0" ixz="0" iyy="0.5423333333" iyz="0" izz="0.018"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><sphere radius="0.07"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.25" rpy="0 0 0"/>
      <geometry><sphere radius="0.07"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.4" rpy="0 0 0"/>
      <geometry><sphere radius="0.07"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.55" rpy="0 0 0"/>
      <geometry><sphere radius="0.07"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.7" rpy="0 0 0"/>
      <geometry><sphere radius="0.07"/></geometry>
    </collision>
  </link>

  <!-- arm_j5 (wrist pitch), (0, 0, 0.8) m from joint 4 -->
  <!-- limits: +-120 deg, effort 30 N m, velocity 0.3 rad/s (engineering estimates, see header) -->
  <joint name="arm_j5" type="revolute">
    <parent link="arm_l4"/>
    <child link="arm_l5"/>
    <origin xyz="0 0 0.8" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.094395102" upper="2.094395102" effort="30" velocity="0.3"/>
  </joint>

  <!-- arm_l5: engineering estimate, 5 kg (CFRP tube + joint drive), solid cylinder r = 0.06 m, L = 0.15 m -->
  <!-- along z, CoM at its geometric centre (0, 0, 0.075) m from joint 5. -->
  <link name="arm_l5">
    <inertial>
      <!-- solid cylinder: I_axial = m r^2 / 2, I_transverse = m (3 r^2 + L^2) / 12 -->
      <origin xyz="0 0 0.075" rpy="0 0 0"/>
      <mass value="5"/>
      <inertia ixx="0.013875" ixy="0" ixz="0" iyy="0.013875" iyz="0" izz="0.009"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.12" rpy="0 0 0"/>
      <geometry><sphere radius="0.07"/></geometry>
    </collision>
  </link>

  <!-- arm_j6 (wrist yaw), (0, 0, 0.15) m from joint 5 -->
  <!-- limits: +-120 deg, effort 30 N m, velocity 0.3 rad/s (engineering estimates, see header) -->
  <joint name="arm_j6" type="revolute">
    <parent link="arm_l5"/>
    <child link="arm_l6"/>
    <origin xyz="0 0 0.15" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.094395102" upper="2.094395102" effort="30" velocity="0.3"/>
  </joint>

  <!-- arm_l6: engineering estimate, 4 kg (CFRP tube + joint drive), solid cylinder r = 0.05 m, L = 0.15 m -->
  <!-- along x, CoM at its geometric centre (0.075, 0, 0) m from joint 6. -->
  <link name="arm_l6">
    <inertial>
      <!-- solid cylinder: I_axial = m r^2 / 2, I_transverse = m (3 r^2 + L^2) / 12 -->
      <origin xyz="0.075 0 0" rpy="0 0 0"/>
      <mass value="4"/>
      <inertia ixx="0.005" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
    <collision>
      <origin xyz="0.075 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.06"/></geometry>
    </collision>
  </link>

  <!-- arm_j7 (wrist roll (with end effector)), (0.15, 0, 0) m from joint 6 -->
  <!-- limits: +-170 deg, effort 20 N m, velocity 0.3 rad/s (engineering estimates, see header) -->
  <joint name="arm_j7" type="revolute">
    <parent link="arm_l6"/>
    <child link="arm_l7"/>
    <origin xyz="0.15 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.967059728" upper="2.967059728" effort="20" velocity="0.3"/>
  </joint>

  <!-- arm_l7: engineering estimate, 4 kg (CFRP tube + joint drive), solid cylinder r = 0.05 m, L = 0.2 m -->
  <!-- along x, CoM at its geometric centre (0.1, 0, 0) m from joint 7. -->
  <link name="arm_l7">
    <inertial>
      <!-- solid cylinder: I_axial = m r^2 / 2, I_transverse = m (3 r^2 + L^2) / 12 -->
      <origin xyz="0.1 0 0" rpy="0 0 0"/>
      <mass value="4"/>
      <inertia ixx="0.005" ixy="0" ixz="0" iyy="0.01583333333" iyz="0" izz="0.01583333333"/>
    </inertial>
    <collision>
      <origin xyz="-0.05 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.07"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.12 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.05"/></geometry>
    </collision>
  </link>

  <!-- Tool frame at the tip of arm_l7, x along the roll axis. -->
  <joint name="arm_ee_joint" type="fixed">
    <parent link="arm_l7"/>
    <child link="arm_ee"/>
    <origin xyz="0.2 0 0" rpy="0 0 0"/>
  </joint>

  <!-- arm_ee: massless tool frame (no inertial, no collision). -->
  <link name="arm_ee"/>

  <!-- rw1: reaction wheel about base x, inside the bus at (-0.4, -0.4, -0.4) m. Limits: 0.1 N m motor torque, 700 rad/s -->
  <!-- (6700 rpm) speed: engineering estimate for a small-satellite wheel. -->
  <joint name="rw1" type="continuous">
    <parent link="base"/>
    <child link="rw1_rotor"/>
    <origin xyz="-0.4 -0.4 -0.4" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit effort="0.1" velocity="700"/>
  </joint>

  <!-- rw1_rotor: engineering estimate, steel/aluminium solid disc m = 4.0 kg, r = 0.125 m, thickness 0.05 m: -->
  <!-- I_axial = m r^2 / 2 = 0.03125 kg m^2, I_transverse = m (3 r^2 + h^2) / 12 = 0.01646 kg m^2. -->
  <!-- Momentum capacity I_axial * 700 rad/s = 21.9 N m s at 0.1 N m torque, within the range of -->
  <!-- commercial small-satellite reaction wheels (roughly 10-50 N m s, 0.1-0.2 N m, 5000-6500 rpm). -->
  <link name="rw1_rotor">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="4"/>
      <inertia ixx="0.03125" ixy="0" ixz="0" iyy="0.01645833333" iyz="0" izz="0.01645833333"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 1.570796327 0"/>
      <geometry><cylinder radius="0.125" length="0.05"/></geometry>
    </collision>
  </link>

  <!-- rw2: reaction wheel about base y, inside the bus at (0.0, -0.4, -0.4) m. Limits: 0.1 N m motor torque, 700 rad/s -->
  <!-- (6700 rpm) speed: engineering estimate for a small-satellite wheel. -->
  <joint name="rw2" type="continuous">
    <parent link="base"/>
    <child link="rw2_rotor"/>
    <origin xyz="0 -0.4 -0.4" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit effort="0.1" velocity="700"/>
  </joint>

  <!-- rw2_rotor: engineering estimate, steel/aluminium solid disc m = 4.0 kg, r = 0.125 m, thickness 0.05 m: -->
  <!-- I_axial = m r^2 / 2 = 0.03125 kg m^2, I_transverse = m (3 r^2 + h^2) / 12 = 0.01646 kg m^2. -->
  <!-- Momentum capacity I_axial * 700 rad/s = 21.9 N m s at 0.1 N m torque, within the range of -->
  <!-- commercial small-satellite reaction wheels (roughly 10-50 N m s, 0.1-0.2 N m, 5000-6500 rpm). -->
  <link name="rw2_rotor">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="4"/>
      <inertia ixx="0.01645833333" ixy="0" ixz="0" iyy="0.03125" iyz="0" izz="0.01645833333"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="-1.570796327 0 0"/>
      <geometry><cylinder radius="0.125" length="0.05"/></geometry>
    </collision>
  </link>

  <!-- rw3: reaction wheel about base z, inside the bus at (0.4, -0.4, -0.4) m. Limits: 0.1 N m motor torque, 700 rad/s -->
  <!-- (6700 rpm) speed: engineering estimate for a small-satellite wheel. -->
  <joint name="rw3" type="continuous">
    <parent link="base"/>
    <child link="rw3_rotor"/>
    <origin xyz="0.4 -0.4 -0.4" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit effort="0.1" velocity="700"/>
  </joint>

  <!-- rw3_rotor: engineering estimate, steel/aluminium solid disc m = 4.0 kg, r = 0.125 m, thickness 0.05 m: -->
  <!-- I_axial = m r^2 / 2 = 0.03125 kg m^2, I_transverse = m (3 r^2 + h^2) / 12 = 0.01646 kg m^2. -->
  <!-- Momentum capacity I_axial * 700 rad/s = 21.9 N m s at 0.1 N m torque, within the range of -->
  <!-- commercial small-satellite reaction wheels (roughly 10-50 N m s, 0.1-0.2 N m, 5000-6500 rpm). -->
  <link name="rw3_rotor">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="4"/>
      <inertia ixx="0.01645833333" ixy="0" ixz="0" iyy="0.01645833333" iyz="0" izz="0.03125"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.125" length="0.05"/></geometry>
    </collision>
  </link>

</robot>
