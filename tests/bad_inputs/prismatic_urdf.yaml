# Broken on purpose: robots/prismatic.urdf has a prismatic joint
format: rrsim-scene/1
name: prismatic_urdf
robot:
  urdf: robots/prismatic.urdf
obstacles:
  - {name: b, type: ball, center: [0.3, 0.3, 0.3], radius: 0.05}
goal: {position: [0.3, 0.0, 0.5]}
