<?xml version="1.0"?>
<!--
arm3: the robot of README "First plan with your own robot" (made up for the example, not a real
spacecraft). A 1.2 m cube base of 100 kg (uniform: 100 * 1.2^2 / 6 = 24 kg m^2 about each axis)
with three reaction wheel rotors inside it (1 kg, axial inertia 0.05 kg m^2, 0.5 N m, 500 rad/s)
and a three-joint arm on its top face: j1 yaw (z) at (0, 0, 0.6) m, j2 and j3 pitch (y), links
0.5 / 0.5 / 0.45 m of 5 / 5 / 2 kg (slender rods: inertias m L^2 / 12 across). Tool frame ee
0.4 m along l3, inside l3's collision box.
-->
<robot name="arm3">
  <link name="base">
    <inertial><mass value="100"/><inertia ixx="24" iyy="24" izz="24" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><box size="1.2 1.2 1.2"/></geometry></collision>
  </link>

  <link name="rotor1"><inertial><mass value="1"/><inertia ixx="0.05" iyy="0.03" izz="0.03" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="rotor2"><inertial><mass value="1"/><inertia ixx="0.03" iyy="0.05" izz="0.03" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="rotor3"><inertial><mass value="1"/><inertia ixx="0.03" iyy="0.03" izz="0.05" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="rw1" type="continuous">
    <parent link="base"/><child link="rotor1"/><origin xyz="0.3 0 0"/><axis xyz="1 0 0"/>
    <limit effort="0.5" velocity="500"/>
  </joint>
  <joint name="rw2" type="continuous">
    <parent link="base"/><child link="rotor2"/><origin xyz="0 0.3 0"/><axis xyz="0 1 0"/>
    <limit effort="0.5" velocity="500"/>
  </joint>
  <joint name="rw3" type="continuous">
    <parent link="base"/><child link="rotor3"/><origin xyz="0 0 -0.3"/><axis xyz="0 0 1"/>
    <limit effort="0.5" velocity="500"/>
  </joint>

  <link name="l1">
    <inertial><origin xyz="0 0 0.25"/><mass value="5"/><inertia ixx="0.1" iyy="0.1" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="0 0 0.25"/><geometry><cylinder radius="0.05" length="0.5"/></geometry></collision>
  </link>
  <link name="l2">
    <inertial><origin xyz="0.25 0 0"/><mass value="5"/><inertia ixx="0.01" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="0.25 0 0"/><geometry><box size="0.5 0.1 0.1"/></geometry></collision>
  </link>
  <link name="l3">
    <inertial><origin xyz="0.2 0 0"/><mass value="2"/><inertia ixx="0.005" iyy="0.03" izz="0.03" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="0.225 0 0"/><geometry><box size="0.45 0.1 0.1"/></geometry></collision>
  </link>
  <link name="ee"/>

  <joint name="j1" type="revolute">
    <parent link="base"/><child link="l1"/><origin xyz="0 0 0.6"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="50" velocity="0.5"/>
  </joint>
  <joint name="j2" type="revolute">
    <parent link="l1"/><child link="l2"/><origin xyz="0 0 0.5"/><axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="50" velocity="0.5"/>
  </joint>
  <joint name="j3" type="revolute">
    <parent link="l2"/><child link="l3"/><origin xyz="0.5 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="50" velocity="0.5"/>
  </joint>
  <joint name="to_ee" type="fixed">
    <parent link="l3"/><child link="ee"/><origin xyz="0.4 0 0"/>
  </joint>
</robot>
