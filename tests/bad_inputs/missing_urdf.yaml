# Broken on purpose: the URDF file does not exist
format: rrsim-scene/1
name: missing_urdf
robot:
  urdf: robots/no_such_arm.urdf
obstacles:
  - {name: b, type: ball, center: [0.3, 0.3, 0.3], radius: 0.05}
goal: {position: [0.3, 0.0, 0.5]}
