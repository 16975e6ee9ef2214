# Broken on purpose: robots/garbage.urdf is binary garbage
format: rrsim-scene/1
name: garbage_urdf
robot:
  urdf: robots/garbage.urdf
obstacles:
  - {name: b, type: ball, center: [0.3, 0.3, 0.3], radius: 0.05}
goal: {position: [0.3, 0.0, 0.5]}
