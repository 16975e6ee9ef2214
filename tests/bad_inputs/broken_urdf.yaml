# Broken on purpose: robots/broken.urdf is not well-formed XML
format: rrsim-scene/1
name: broken_urdf
robot:
  urdf: robots/broken.urdf
obstacles:
  - {name: b, type: ball, center: [0.3, 0.3, 0.3], radius: 0.05}
goal: {position: [0.3, 0.0, 0.5]}
