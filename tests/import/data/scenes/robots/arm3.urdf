<?xml version="1.0"?>
<!-- A 3-joint R P P' chain that fits spec section 1: L0 0.1, L1 0.2, L2 0.3, L3 0.15 m, radius 0.025 m. -->
<robot name="arm3">
  <link name="l0">
    <collision><origin xyz="0 0 0.05"/><geometry><cylinder radius="0.025" length="0.1"/></geometry></collision>
  </link>
  <link name="l1">
    <collision><origin xyz="0 0 0.1"/><geometry><cylinder radius="0.025" length="0.2"/></geometry></collision>
  </link>
  <link name="l2">
    <collision><origin xyz="0 0 0.15"/><geometry><cylinder radius="0.025" length="0.3"/></geometry></collision>
  </link>
  <link name="l3">
    <collision><origin xyz="0 0 0.075"/><geometry><cylinder radius="0.025" length="0.15"/></geometry></collision>
  </link>
  <joint name="j1" type="revolute">
    <parent link="l0"/><child link="l1"/><origin xyz="0 0 0.1"/><axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="1" velocity="1"/>
  </joint>
  <joint name="j2" type="revolute">
    <parent link="l1"/><child link="l2"/><origin xyz="0 0 0.2"/><axis xyz="1 0 0"/>
    <limit lower="-1.5" upper="1.5" effort="1" velocity="1"/>
  </joint>
  <joint name="j3" type="continuous">
    <parent link="l2"/><child link="l3"/><origin xyz="0 0 0.3"/><axis xyz="0 1 0"/>
  </joint>
</robot>
