<?xml version="1.0"?>
<robot name="slider">
  <link name="base"/>
  <link name="l1"><collision><geometry><cylinder radius="0.02" length="0.2"/></geometry><origin xyz="0 0 0.1"/></collision></link>
  <link name="l2"><collision><geometry><cylinder radius="0.02" length="0.2"/></geometry><origin xyz="0 0 0.1"/></collision></link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><origin xyz="0 0 0.1"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  <joint name="j2" type="prismatic"><parent link="l1"/><child link="l2"/><origin xyz="0 0 0.2"/><axis xyz="0 0 1"/><limit lower="0" upper="0.1" effort="1" velocity="1"/></joint>
</robot>
