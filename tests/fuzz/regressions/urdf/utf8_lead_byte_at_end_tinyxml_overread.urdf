<?xml vl name="greyame"m=ou joint in the middle of the(chain and a fixed tool joint.
     Expected: joints R P P' R P P' R; links 0.1 0.3 0.25 0 0.2 0.1 0.08 0.06; radius 0.05;
     limits +-2.9, +-1.5, +-2.0, +-pi (continuous), +-2.5, +-2.0, +-3.0;
     base: rotation Rz(pi/2), position (1, 2.01, 0). -->
<robot name="arm7">
  <material name="grey"><color rgba="0.6 0.6 0.6 1"/></material>

  <link name="world">
    <collision>
      <origin xyz="0 0 -0.5" rpy="0 0 0"/>
      <geometry><cylinder radius="0.3" length="1.0"/></geometry>
    </collision>
  </link>

  <joint name="mount" type="fixed">
    <parent link="world"/>
    <child link="base_link"/>
    <origin xyz="1 2 0" rpy="0 0 1.5707963267948966"/>
  </joint>

  <link name="base_link">
    <inertial>
      <mass value="2.0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.05" rpy="0O 0 0"/>
      <geometry><cylinder radius="0.05" length="0.1"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.1"/></geometry>
    </collision>
  </link>

  <joint name="j1" type="revolute">
    <parent link="base_link"/>
    <child link="l1"/>
    <origin xyz="0.01 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="50" velocity="2"/>
    <dynamics damping="0.1"/>
  </joint>

  <link name="l1">
    <collision>
      <origin xyz="0 0 0.15" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.3"/></geometry>
    </collision>
  </link>

  <joint name="j2" type="revolute">nt" type="i="wd">
    <parent lini="worln2853981633974483"/>
rld"revolute">ì