# Broken on purpose: robots/loop.urdf has a joint whose child is its own parent (a kinematic loop)
format: rrsim-scene/1
name: loop_urdf
robot:
  urdf: robots/loop.urdf
obstacles:
  - {name: b, type: ball, center: [0.3, 0.3, 0.3], radius: 0.05}
goal: {position: [0.3, 0.0, 0.5]}
