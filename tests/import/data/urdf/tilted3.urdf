<?xml version="1.0"?>
<!-- A 3-joint chain whose first joint carries the base rotation (pitch 90 degrees), and whose
     tool length comes from the last link's collision cylinder (no tool joint).
     J1's origin xyz (0.2 0 0.1) along its rotated z (+x of the root) gives L0 = 0.2 and
     a base at (0 0 0.1). Expected: joints P R P'; links 0.2 0.15 0.1 0.12; radius 0.03. -->
<robot name='tilted3'>
  <link name='root'/>
  <joint name='a' type='revolute'>
    <parent link='root'/>
    <child link='la'/>
    <origin xyz='0.2 0 0.1' rpy='0 1.5707963267948966 0'/>
    <axis xyz='1 0 0'/>
    <limit lower='-1' upper='1' effort='1' velocity='1'/>
  </joint>
  <link name='la'>
    <collision><origin xyz='0 0 0.075'/><geometry><cylinder radius='0.03' length='0.15'/></geometry></collision>
  </link>
  <joint name='b' type='revolute'>
    <parent link='la'/>
    <child link='lb'/>
    <origin xyz='0 0 0.15'/>
    <axis xyz='0 0 1'/>
    <limit lower='-0.5' upper='2' effort='1' velocity='1'/>
  </joint>
  <link name='lb'>
    <collision><origin xyz='0 0 0.05'/><geometry><cylinder radius='0.02' length='0.1'/></geometry></collision>
  </link>
  <joint name='c' type='revolute'>
    <parent link='lb'/>
    <child link='lc'/>
    <origin xyz='0 0 0.1'/>
    <axis xyz='0 1 0'/>
    <limit lower='-3' upper='-1' effort='1' velocity='1'/>
  </joint>
  <link name='lc'>
    <visual><origin xyz='0 0 0.06'/><geometry><cylinder radius='0.03' length='0.12'/></geometry></visual>
    <collision><origin xyz='0 0 0.06'/><geometry><cylinder radius='0.03' length='0.12'/></geometry></collision>
  </link>
</robot>
