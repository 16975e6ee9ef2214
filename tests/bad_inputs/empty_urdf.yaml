# Broken on purpose: robots/empty.urdf is an empty file
format: rrsim-scene/1
name: empty_urdf
robot:
  urdf: robots/empty.urdf
obstacles:
  - {name: b, type: ball, center: [0.3, 0.3, 0.3], radius: 0.05}
goal: {position: [0.3, 0.0, 0.5]}
